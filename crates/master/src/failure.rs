//! Why a run ended early, in plain words for the engineer running it: which sleeper, which
//! law, why, and what to try. The FMU explains a discarded passage to an FMI programmer
//! (CONTRACT.md "Behaviour on bad input": the call, the variable, how to restore a state);
//! this module reads the sleepers and the cause out of that text, and keeps the text itself
//! as the detail.

use crate::config::{Config, LawName};

/// A run's early end.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// The plain explanation (summary.json `failure`, the CLI's line).
    pub message: String,
    /// The FMU's own words, or the master's check that stopped the run (`failureDetail`).
    pub detail: String,
    /// The sleepers (1-based) that failed (`failedSleepers`; on the plots).
    pub sleepers: Vec<usize>,
}

/// The numbers `i` of every `sleeper[i]` in `text`, in order of appearance, each once.
pub fn sleepers_named(text: &str) -> Vec<usize> {
    let mut v = Vec::new();
    for (k, _) in text.match_indices("sleeper[") {
        let rest = &text[k + "sleeper[".len()..];
        let digits: String = rest.chars().take_while(char::is_ascii_digit).collect();
        if rest[digits.len()..].starts_with(']') {
            if let Ok(i) = digits.parse::<usize>() {
                if !v.contains(&i) {
                    v.push(i);
                }
            }
        }
    }
    v
}

/// "sleeper 9" or "sleepers 3, 4 and 9".
fn which(sleepers: &[usize]) -> String {
    match sleepers {
        [] => "a sleeper".into(),
        [one] => format!("sleeper {one}"),
        [rest @ .., last] => format!(
            "sleepers {} and {last}",
            rest.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

const FEEDBACK_HINT: &str = "the settlement fed back at the sleeper–ballast interface instead of the rail irregularity ([parameters] \"track.feedbackMode\" = 1, docs/master.md)";

/// The FMU discarded the passage after N = `n` (fmi2Discard); `detail` is what it logged.
pub fn discarded(cfg: &Config, n: f64, detail: &str) -> Failure {
    let law = cfg.law.name.label();
    let keep = format!("The last good state, N = {n}, is in sleepers.csv and on the plots.");
    if detail.contains("settlement law failed") {
        // "sleeper[i]: …" after the law's failure: the failed sleepers (the message names the
        // sleepers of a law failure only after its "settlement law failed" clause).
        let tail = &detail[detail.find("settlement law failed").unwrap_or(0)..];
        let sleepers = sleepers_named(tail);
        let why = if matches!(
            cfg.law.name,
            LawName::SemiAnalytical | LawName::SemiAnalyticalNumerical
        ) {
            "the stress reached the ballast's ultimate stress σu (law.semi.sigmaU; Eq. 8, 11): the trackbed there cannot carry this load"
        } else {
            "the law cannot continue from the load it saw"
        };
        return Failure {
            message: format!(
                "track failure after N = {n}: the {law} settlement law failed at {} in the next passage: {why}. {keep} Try: a larger law.semi.sigmaU if it was set below what the track carries, a lower vehicle.axleLoad or vehicle.speed, or {FEEDBACK_HINT}.",
                which(&sleepers)
            ),
            detail: detail.to_string(),
            sleepers,
        };
    }
    if detail.contains("loss of contact") {
        return Failure {
            message: format!(
                "track failure after N = {n}: a wheel lost contact with the rail for too long in the next passage (the {law} settlements have made the rail too rough for the contact model at this speed). {keep} Try: a lower vehicle.speed, a smaller schedule.maxIncrement, or {FEEDBACK_HINT}."
            ),
            detail: detail.to_string(),
            sleepers: Vec::new(),
        };
    }
    let sleepers = sleepers_named(detail);
    Failure {
        message: format!(
            "track failure after N = {n}: the FMU refused the next passage ({}). {keep} Try: a lower vehicle.speed or {FEEDBACK_HINT}.",
            first_sentence(detail)
        ),
        detail: detail.to_string(),
        sleepers,
    }
}

/// Sleeper `sleeper` (1-based) settled `settlement` [m], beyond the configured limit.
pub fn run_away(cfg: &Config, n: f64, sleeper: usize, settlement: f64) -> Failure {
    let limit = cfg.settlement_limit();
    Failure {
        message: format!(
            "track failure at N = {n}: sleeper {sleeper} settled {:.1} mm, beyond maxSettlement = {} mm: the dynamic-load feedback ran away (the {} settlement roughens the rail, the rougher rail loads the sleeper harder, and so on). Its state at N = {n} is in sleepers.csv and on the plots. Try: {FEEDBACK_HINT}, or a lower vehicle.speed.",
            settlement * 1e3,
            limit * 1e3,
            cfg.law.name.label()
        ),
        detail: format!(
            "sleeper[{sleeper}] settled {settlement:.4} m, beyond maxSettlement = {limit} m (run-away dynamic-load feedback)"
        ),
        sleepers: vec![sleeper],
    }
}

/// The first clause of the FMU's explanation, without its call name ("fmi2DoStep: ").
fn first_sentence(detail: &str) -> String {
    let mut body = detail.rsplit(" | ").next().unwrap_or(detail);
    // "fmi2DoStep returned fmi2Discard: fmi2DoStep: …": every call name off.
    while let Some((head, rest)) = body.split_once(": ") {
        if !head.starts_with("fmi2") {
            break;
        }
        body = rest;
    }
    body.split(". ").next().unwrap_or(body).trim().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sleepers_are_read_from_the_fmu_text() {
        assert_eq!(
            sleepers_named("a sleeper[9]: x; sleeper[12] and sleeper[9], sleeper[x]"),
            vec![9, 12]
        );
        assert_eq!(sleepers_named("sleeper[3"), Vec::<usize>::new());
    }

    fn cfg(law: &str) -> Config {
        Config::from_toml_str(
            &format!(
                "cycles = 1000\n[vehicle]\npreset = \"class91\"\n[law]\nname = \"{law}\"\n[schedule]\nkind = \"fixed\"\ndeltaN = 100\n"
            ),
            "test",
        )
        .unwrap()
    }

    const LAW: &str = "fmi2DoStep returned fmi2Discard: fmi2SetReal: cyclesPerPassage = Real(23.5) | fmi2DoStep: settlement law failed at 2 sleeper(s) at the end of passage 7 (cycles 164.5): sleeper[4]: the law reports failure; sleeper[11]: the law reports failure. The step stopped at t = 2.1 (fmi2GetRealStatus(fmi2LastSuccessfulTime)); restore a state saved before the step with fmi2SetFMUstate and continue with a smaller cyclesPerPassage";

    #[test]
    fn a_law_failure_in_plain_words() {
        let f = discarded(&cfg("semi-analytical"), 141.0, LAW);
        assert_eq!(f.sleepers, vec![4, 11]);
        for part in [
            "after N = 141",
            "semi-analytical",
            "sleepers 4 and 11",
            "σu",
            "N = 141, is in sleepers.csv",
            "feedbackMode",
        ] {
            assert!(f.message.contains(part), "{part:?} in {}", f.message);
        }
        assert!(!f.message.contains("fmi2") && !f.message.contains("Real("));
        assert_eq!(f.detail, LAW);
        // Other laws have no σu.
        assert!(!discarded(&cfg("sato"), 141.0, LAW).message.contains("σu"));
    }

    #[test]
    fn a_loss_of_contact_and_a_run_away_in_plain_words() {
        let d = "fmi2DoStep returned fmi2Discard: fmi2DoStep: long loss of contact in passage 851: a wheel was off the rail in 40 of 100 time steps (40 %, at most 20 % allowed; see lossOfContactSteps): the rail is too rough or the speed too high for the contact model. The step stopped at t = 3";
        let f = discarded(&cfg("sato"), 291708.0, d);
        assert!(f.sleepers.is_empty());
        assert!(
            f.message.contains("lost contact with the rail"),
            "{}",
            f.message
        );
        assert!(f.message.contains("vehicle.speed") && !f.message.contains("fmi2"));
        let r = run_away(&cfg("sato"), 460109.0, 179, 0.1005);
        assert_eq!(r.sleepers, vec![179]);
        assert!(r
            .message
            .contains("sleeper 179 settled 100.5 mm, beyond maxSettlement = 100 mm"));
        assert!(r.message.contains("track failure at N = 460109"));
    }

    #[test]
    fn another_discard_keeps_the_fmu_reason_without_its_call_names() {
        let d = "fmi2DoStep returned fmi2Discard: fmi2DoStep: something new at sleeper[2]. The step stopped at t = 3";
        let f = discarded(&cfg("guerin"), 10.0, d);
        assert_eq!(f.sleepers, vec![2]);
        assert!(
            f.message.contains("(something new at sleeper[2])"),
            "{}",
            f.message
        );
    }

    #[test]
    fn one_or_more_sleepers_in_words() {
        assert_eq!(which(&[9]), "sleeper 9");
        assert_eq!(which(&[3, 4, 9]), "sleepers 3, 4 and 9");
    }
}
