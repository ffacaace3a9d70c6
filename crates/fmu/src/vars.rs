//! The variable table: the one source of truth for every FMU variable (name, value
//! reference, type, causality, variability, initial, unit, description, start, range).
//! `modelDescription.xml`, `documentation/index.html` and the value-reference dispatch of
//! `fmi2Get*`/`fmi2Set*` (and the CLI's `native-run --set NAME=VALUE`) are all generated
//! from it.
//!
//! Value references are the position in the table (0, 1, 2, …; unique across types), so the
//! dispatch is a vector index. Per-sleeper variables are generated for the track's `n`
//! sleepers, grouped by field (`sleeper[1..n].stiffness`, then `sleeper[1..n].…`).

use std::fmt::Write as _;

use crate::error::{Error, Num};
use crate::model::{Model, ModelParams};
use crate::settlement::LawKind;
use crate::track::FeedbackMode;
use crate::Result;

use super::laws::{self, LawEntry};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

impl VarType {
    pub fn as_str(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    /// Start value given (parameters, inputs).
    Exact,
    /// Computed by the FMU (outputs, calculated parameters): listed in InitialUnknowns.
    Calculated,
}

impl Initial {
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// A value of one of the three types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The values a settable variable accepts (checked in `fmi2Set*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// Any finite number.
    Finite,
    /// Finite and > 0 (the XML says min="0": FMI ranges are inclusive).
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite and within [lo, hi].
    Closed(f64, f64),
    /// Finite and within lo..hi, each end open or closed (infinite ends allowed).
    Interval {
        lo: f64,
        hi: f64,
        lo_open: bool,
        hi_open: bool,
    },
    /// Integer within [lo, hi].
    Int(i32, i32),
    /// Either Boolean value.
    Bool,
    /// Not settable (outputs, calculated parameters).
    None,
}

impl Range {
    /// (min, max) for the XML.
    pub fn bounds(self) -> (Option<f64>, Option<f64>) {
        match self {
            Range::Positive | Range::NonNegative => (Some(0.0), None),
            Range::Closed(lo, hi) => (Some(lo), Some(hi)),
            Range::Interval { lo, hi, .. } => {
                (lo.is_finite().then_some(lo), hi.is_finite().then_some(hi))
            }
            Range::Int(lo, hi) => (Some(lo as f64), Some(hi as f64)),
            Range::Finite | Range::Bool | Range::None => (None, None),
        }
    }

    /// Human-readable description of what is accepted.
    pub fn describe(self) -> String {
        match self {
            Range::Finite => "a finite number".into(),
            Range::Positive => "a finite number > 0".into(),
            Range::NonNegative => "a finite number >= 0".into(),
            Range::Closed(lo, hi) => format!("a finite number in [{lo}, {hi}]"),
            Range::Interval {
                lo,
                hi,
                lo_open,
                hi_open,
            } => {
                let l = if lo == f64::NEG_INFINITY {
                    "(-inf".to_string()
                } else {
                    format!("{}{lo}", if lo_open { "(" } else { "[" })
                };
                let h = if hi == f64::INFINITY {
                    "inf)".to_string()
                } else {
                    format!("{hi}{}", if hi_open { ")" } else { "]" })
                };
                format!("a finite number in {l}, {h}")
            }
            Range::Int(lo, hi) => format!("an integer in [{lo}, {hi}]"),
            Range::Bool => "true or false".into(),
            Range::None => "nothing (not settable)".into(),
        }
    }

    pub fn accepts_real(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Finite => true,
                Range::Positive => v > 0.0,
                Range::NonNegative => v >= 0.0,
                Range::Closed(lo, hi) => v >= lo && v <= hi,
                Range::Interval {
                    lo,
                    hi,
                    lo_open,
                    hi_open,
                } => {
                    (if lo_open { v > lo } else { v >= lo })
                        && (if hi_open { v < hi } else { v <= hi })
                }
                Range::Int(..) | Range::Bool | Range::None => false,
            }
    }

    pub fn accepts_integer(self, v: i32) -> bool {
        matches!(self, Range::Int(lo, hi) if v >= lo && v <= hi)
    }
}

/// What a variable is in the model (the dispatch target). Indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarId {
    VehicleSpeed,
    AxleLoad,
    UnsprungMass,
    BogieMass,
    BogiePitchInertia,
    PrimaryStiffness,
    PrimaryDamping,
    Wheelbase,
    SleeperSpacing,
    RailBendingStiffness,
    RailMass,
    PadStiffness,
    PadDamping,
    SleeperMass,
    BallastDamping,
    SoffitArea,
    HertzConstant,
    IrregularityScale,
    FeedbackMode,
    Law,
    LawParam(usize),
    TimeStep,
    ElementsPerBay,
    RunInSleepers,
    RunOutSleepers,
    LeadIn,
    LeadOut,
    Window,
    WindowAhead,
    WindowBehind,
    CyclesPerPassage,
    PassageDuration,
    ContactForce(usize),
    ContactForcePeak(usize),
    ContactForceMin(usize),
    SleeperStiffness(usize),
    SettlementIncrement(usize),
    SleeperForce(usize),
    ForcePeak(usize),
    DeflectionPeak(usize),
    StressPeak(usize),
    Settlement(usize),
    Failed(usize),
    OutOfRange(usize),
    Cycles,
    Passages,
    SettlementMean,
    SettlementMax,
    SettlementStd,
    FailedSleepers,
    OutOfRangeSleepers,
    LossOfContactSteps,
    MaxPassageWork,
    ContinueAfterFailure,
    TrackFailed,
}

/// One row of the table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Initial,
    pub unit: Option<String>,
    pub description: String,
    /// Start value (parameters and inputs).
    pub start: Option<Value>,
    pub range: Range,
    /// Where the default comes from (documentation).
    pub source: String,
    pub id: VarId,
}

impl Variable {
    /// Settable in the set-up phase (Instantiated, InitializationMode).
    pub fn settable_before_init(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
    /// Settable while stepping (StepComplete): inputs and tunable parameters.
    pub fn settable_while_stepping(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// The whole table for one FMU (one track, hence one sleeper count).
#[derive(Debug, Clone)]
pub struct VarTable {
    pub vars: Vec<Variable>,
    pub n_sleepers: usize,
    pub laws: Vec<LawEntry>,
    /// FNV-1a of the complete default parameters (postcard bytes), so the GUID also covers
    /// what no variable shows (e.g. the irregularity profile).
    pub params_digest: u64,
}

/// Builder: appends rows, value reference = position.
struct B {
    vars: Vec<Variable>,
}

impl B {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: impl Into<String>,
        id: VarId,
        ty: VarType,
        causality: Causality,
        variability: Variability,
        unit: Option<&str>,
        description: impl Into<String>,
        start: Option<Value>,
        range: Range,
        source: impl Into<String>,
    ) {
        let initial = match causality {
            Causality::Parameter | Causality::Input => Initial::Exact,
            Causality::CalculatedParameter | Causality::Output => Initial::Calculated,
        };
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            name: name.into(),
            vr,
            ty,
            causality,
            variability,
            initial,
            unit: unit.map(str::to_string),
            description: description.into(),
            start,
            range,
            source: source.into(),
            id,
        });
    }

    #[allow(clippy::too_many_arguments)]
    fn param(
        &mut self,
        name: &str,
        id: VarId,
        unit: &str,
        desc: &str,
        start: f64,
        range: Range,
        source: &str,
    ) {
        self.push(
            name,
            id,
            VarType::Real,
            Causality::Parameter,
            Variability::Fixed,
            Some(unit),
            desc,
            Some(Value::Real(start)),
            range,
            source,
        );
    }

    fn int_param(
        &mut self,
        name: &str,
        id: VarId,
        desc: &str,
        start: i32,
        range: Range,
        source: &str,
    ) {
        self.push(
            name,
            id,
            VarType::Integer,
            Causality::Parameter,
            Variability::Fixed,
            None,
            desc,
            Some(Value::Integer(start)),
            range,
            source,
        );
    }

    fn output(
        &mut self,
        name: impl Into<String>,
        id: VarId,
        ty: VarType,
        variability: Variability,
        unit: Option<&str>,
        desc: impl Into<String>,
    ) {
        self.push(
            name,
            id,
            ty,
            Causality::Output,
            variability,
            unit,
            desc,
            None,
            Range::None,
            "computed",
        );
    }
}

const SRC_TRACK: &str = "the packaged track file (resources/track/), see data/tracks/README.md";
const SRC_SOLVER: &str =
    "the engine's defaults from its convergence study (dynamics module, docs/engine.md)";

fn usize_to_i32(name: &str, v: usize) -> i32 {
    i32::try_from(v).unwrap_or_else(|_| panic!("{name} = {v} does not fit an FMI Integer"))
}

impl VarTable {
    /// The table for these default parameters (their values become the start values).
    pub fn new(d: &ModelParams) -> Self {
        let n = d.n_sleepers();
        let laws = laws::entries();
        let mut b = B { vars: Vec::new() };
        let v = &d.vehicle;
        let c = |lo: f64, hi: f64| Range::Closed(lo, hi);
        b.push(
            "vehicle.speed",
            VarId::VehicleSpeed,
            VarType::Real,
            Causality::Parameter,
            Variability::Tunable,
            Some("m/s"),
            "Running speed; a change takes effect from the next passage",
            Some(Value::Real(v.speed)),
            c(0.1, 150.0),
            "Table 4 via the packaged vehicle preset (Class 91: 200 km/h; freight: 80 km/h)",
        );
        b.param(
            "vehicle.axleLoad",
            VarId::AxleLoad,
            "kg",
            "Mass per axle; static wheel load is axleLoad*g/2",
            v.axle_load,
            c(1000.0, 50_000.0),
            "Table 4 via the packaged vehicle preset (Class 91: 20 t; freight: 22.5 t)",
        );
        b.param(
            "vehicle.unsprungMass",
            VarId::UnsprungMass,
            "kg",
            "Unsprung mass per wheelset; each modelled wheel carries half",
            v.unsprung_mass,
            c(50.0, 10_000.0),
            "Table 4 via the packaged vehicle preset (Class 91: 1300 kg; freight: 1350 kg)",
        );
        b.param(
            "vehicle.bogieMass",
            VarId::BogieMass,
            "kg",
            "Half the bogie frame mass",
            v.bogie_mass,
            c(10.0, 20_000.0),
            "assumed typical bogie frame (vehicle module, docs/engine.md): Class 91 1300 kg, freight 650 kg",
        );
        b.param(
            "vehicle.bogiePitchInertia",
            VarId::BogiePitchInertia,
            "kg.m2",
            "Half the bogie frame pitch inertia",
            v.bogie_pitch_inertia,
            c(1.0, 100_000.0),
            "assumed: about m*(wb^2 + depth^2)/12 of the frame (vehicle module, docs/engine.md)",
        );
        b.param(
            "vehicle.primaryStiffness",
            VarId::PrimaryStiffness,
            "N/m",
            "Primary suspension stiffness per wheel",
            v.primary_stiffness,
            c(1e4, 1e9),
            "assumed typical primary suspension (vehicle module, docs/engine.md)",
        );
        b.param(
            "vehicle.primaryDamping",
            VarId::PrimaryDamping,
            "N.s/m",
            "Primary suspension damping per wheel",
            v.primary_damping,
            c(0.0, 1e7),
            "assumed typical primary damping (vehicle module, docs/engine.md)",
        );
        b.param(
            "vehicle.wheelbase",
            VarId::Wheelbase,
            "m",
            "Distance between the two wheels",
            v.wheelbase,
            c(0.5, 20.0),
            "assumed typical bogie wheelbase: locomotive 3.35 m, Y25 freight 1.8 m (vehicle module)",
        );
        b.param(
            "contact.hertzConstant",
            VarId::HertzConstant,
            "N/m1.5",
            "Hertz constant C of F = C*delta^1.5",
            v.contact.hertz_constant,
            c(1e8, 1e13),
            "8.7e10 N/m^1.5 for a ~0.46 m wheel on a UIC60 rail (contact module)",
        );
        let t = &d.track.params;
        b.param(
            "track.sleeperSpacing",
            VarId::SleeperSpacing,
            "m",
            "Distance between sleepers",
            t.sleeper_spacing,
            c(0.3, 1.2),
            "usual UK/European concrete-sleeper spacing, 0.6-0.65 m (track module)",
        );
        b.param(
            "track.railBendingStiffness",
            VarId::RailBendingStiffness,
            "N.m2",
            "E*I of one rail",
            t.rail_bending_stiffness,
            c(1e5, 1e8),
            "UIC60 (60E1) rail: E = 210 GPa, I = 3.04e-5 m^4 (EN 13674-1)",
        );
        b.param(
            "track.railMass",
            VarId::RailMass,
            "kg/m",
            "Mass of one rail per length",
            t.rail_mass,
            c(10.0, 200.0),
            "UIC60 (60E1) rail, 60.3 kg/m (EN 13674-1)",
        );
        b.param(
            "track.padStiffness",
            VarId::PadStiffness,
            "N/m",
            "Rail pad stiffness per rail seat",
            t.pad_stiffness,
            c(1e6, 1e11),
            "assumed medium-stiff studded pad, inside the 100-1000 MN/m used in VTI studies (track module)",
        );
        b.param(
            "track.padDamping",
            VarId::PadDamping,
            "N.s/m",
            "Rail pad damping per rail seat",
            t.pad_damping,
            c(0.0, 1e7),
            "assumed typical (tens of kN.s/m are usual in VTI models; track module)",
        );
        b.param(
            "track.sleeperMass",
            VarId::SleeperMass,
            "kg",
            "Half a sleeper (one rail seat)",
            t.sleeper_mass,
            c(1.0, 2000.0),
            "half of a ~290 kg UK G44 concrete sleeper (track module)",
        );
        b.param(
            "track.ballastDamping",
            VarId::BallastDamping,
            "N.s/m",
            "Trackbed (ballast) damping per sleeper end",
            t.ballast_damping,
            c(0.0, 1e7),
            "assumed typical per sleeper end (tens of kN.s/m; track module)",
        );
        b.param(
            "track.soffitArea",
            VarId::SoffitArea,
            "m2",
            "Soffit area of a whole sleeper, As of Eq. 14 (stress = force/(As/2))",
            t.soffit_area,
            c(0.01, 5.0),
            "G44 sleeper, 2.5 m x 0.285 m at the base (track module)",
        );
        b.param(
            "track.irregularityScale",
            VarId::IrregularityScale,
            "1",
            "Multiplies the track's initial vertical rail irregularity (1 as packaged, 0 a perfectly smooth rail); settlement feedback is unaffected",
            d.track.irregularity_scale,
            c(0.0, 100.0),
            "1: the packaged irregularity unscaled (track module: synthetic FRA class 6 profile unless the track file gives one)",
        );
        b.int_param(
            "track.feedbackMode",
            VarId::FeedbackMode,
            "How settlement enters the dynamics: 0 as rail irregularity (the paper, Section 5.1), 1 at the sleeper-ballast interface (the trackbed spring's base moves down and takes no tension, so a sleeper can hang over a void; past the paper, its Section 6)",
            feedback_code(d.track.feedback),
            Range::Int(0, 1),
            "0: the paper's approach (track module)",
        );
        b.int_param(
            "settlement.law",
            VarId::Law,
            "Settlement law: 0 external (sleeper[i].settlementIncrement inputs), 1 Guerin, 2 Sato, 3 Frohling, 4 semi-analytical (closed form per cycle), 5 semi-analytical (numerical integration of Eq. 8)",
            d.law.code(),
            Range::Int(0, 5),
            "the packager's --law option (default 4, the paper's semi-analytical model)",
        );
        for (k, e) in laws.iter().enumerate() {
            let start = (e.get)(&d.law_params);
            let (ty, unit, start) = match e.ty {
                VarType::Integer => (VarType::Integer, None, Value::Integer(start as i32)),
                _ => (VarType::Real, e.unit.as_deref(), Value::Real(start)),
            };
            b.push(
                e.name.clone(),
                VarId::LawParam(k),
                ty,
                Causality::Parameter,
                Variability::Fixed,
                unit,
                e.description.clone(),
                Some(start),
                e.range,
                e.source.clone(),
            );
        }
        let s = &d.solver;
        b.param(
            "solver.timeStep",
            VarId::TimeStep,
            "s",
            "Target time step; the actual dt is passageDuration/ceil(passageDuration/timeStep)",
            s.time_step,
            c(1e-7, 1e-2),
            SRC_SOLVER,
        );
        b.int_param(
            "solver.elementsPerBay",
            VarId::ElementsPerBay,
            "Rail beam elements per sleeper bay",
            usize_to_i32("elementsPerBay", s.elements_per_bay),
            Range::Int(1, 64),
            SRC_SOLVER,
        );
        b.int_param(
            "solver.runInSleepers",
            VarId::RunInSleepers,
            "Extra sleepers before the first measured sleeper",
            usize_to_i32("runInSleepers", s.run_in_sleepers),
            Range::Int(2, 10_000),
            SRC_SOLVER,
        );
        b.int_param(
            "solver.runOutSleepers",
            VarId::RunOutSleepers,
            "Extra sleepers after the last measured sleeper",
            usize_to_i32("runOutSleepers", s.run_out_sleepers),
            Range::Int(2, 10_000),
            SRC_SOLVER,
        );
        b.param("solver.leadIn", VarId::LeadIn, "m", "Distance of the leading wheel before the first measured sleeper at the start of a passage", s.lead_in, c(0.0, 1000.0), SRC_SOLVER);
        b.param(
            "solver.leadOut",
            VarId::LeadOut,
            "m",
            "Distance of the trailing wheel past the last measured sleeper at the end of a passage",
            s.lead_out,
            c(0.0, 1000.0),
            SRC_SOLVER,
        );
        b.push(
            "solver.window",
            VarId::Window,
            VarType::Boolean,
            Causality::Parameter,
            Variability::Fixed,
            None,
            "Integrate only a window of track travelling with the vehicle (false: the whole track)",
            Some(Value::Boolean(s.window)),
            Range::Bool,
            SRC_SOLVER,
        );
        b.param(
            "solver.windowAhead",
            VarId::WindowAhead,
            "m",
            "Window length ahead of the leading wheel",
            s.window_ahead,
            c(1.0, 1000.0),
            SRC_SOLVER,
        );
        b.param(
            "solver.windowBehind",
            VarId::WindowBehind,
            "m",
            "Window length behind the trailing wheel",
            s.window_behind,
            c(1.0, 1000.0),
            SRC_SOLVER,
        );
        b.push(
            "cyclesPerPassage",
            VarId::CyclesPerPassage,
            VarType::Real,
            Causality::Input,
            // Discrete: read once, at the passage's end (masters hold it, never interpolate).
            Variability::Discrete,
            Some("1"),
            "Load cycles (delta N) applied at the end of each passage",
            Some(Value::Real(crate::model::DEFAULT_CYCLES_PER_PASSAGE)),
            Range::NonNegative,
            "CONTRACT.md",
        );
        b.push(
            "passageDuration",
            VarId::PassageDuration,
            VarType::Real,
            Causality::CalculatedParameter,
            // Tunable: it follows the tunable vehicle.speed (from the next passage on).
            Variability::Tunable,
            Some("s"),
            "Simulation time one passage takes at the speed of the passage in progress (n_steps*dt exactly)",
            None,
            Range::None,
            "computed",
        );
        for j in 0..2 {
            b.output(
                format!("wheel[{}].contactForce", j + 1),
                VarId::ContactForce(j),
                VarType::Real,
                Variability::Continuous,
                Some("N"),
                "Wheel-rail contact force now",
            );
        }
        for j in 0..2 {
            b.output(
                format!("wheel[{}].contactForcePeak", j + 1),
                VarId::ContactForcePeak(j),
                VarType::Real,
                Variability::Discrete,
                Some("N"),
                "Peak contact force over the last completed passage",
            );
        }
        for j in 0..2 {
            b.output(
                format!("wheel[{}].contactForceMin", j + 1),
                VarId::ContactForceMin(j),
                VarType::Real,
                Variability::Discrete,
                Some("N"),
                "Minimum contact force over the last completed passage (0: loss of contact)",
            );
        }
        for i in 0..n {
            b.push(
                format!("sleeper[{}].stiffness", i + 1),
                VarId::SleeperStiffness(i),
                VarType::Real,
                Causality::Parameter,
                Variability::Fixed,
                Some("N/m"),
                "Trackbed (ballast) stiffness under this sleeper end",
                Some(Value::Real(d.track.stiffness[i])),
                Range::Closed(1e5, 1e10),
                SRC_TRACK,
            );
        }
        for i in 0..n {
            b.push(
                format!("sleeper[{}].settlementIncrement", i + 1),
                VarId::SettlementIncrement(i),
                VarType::Real,
                Causality::Input,
                Variability::Continuous,
                Some("m"),
                "With settlement.law = 0 only: added to this sleeper's settlement at the end of each passage",
                Some(Value::Real(0.0)),
                Range::Finite,
                "CONTRACT.md",
            );
        }
        type Field = (
            fn(usize) -> VarId,
            &'static str,
            VarType,
            Variability,
            Option<&'static str>,
            &'static str,
        );
        let per_sleeper: [Field; 7] = [
            (VarId::SleeperForce, "force", VarType::Real, Variability::Continuous, Some("N"), "Force from this sleeper end into the ballast now, due to the vehicle (track self-weight excluded)"),
            (VarId::ForcePeak, "forcePeak", VarType::Real, Variability::Discrete, Some("N"), "Peak of force over the last completed passage"),
            (VarId::DeflectionPeak, "deflectionPeak", VarType::Real, Variability::Discrete, Some("m"), "Peak elastic sleeper deflection (downwards) over the last completed passage"),
            (VarId::StressPeak, "stressPeak", VarType::Real, Variability::Discrete, Some("Pa"), "Peak ballast stress (Eq. 14) over the last completed passage"),
            (VarId::Settlement, "settlement", VarType::Real, Variability::Discrete, Some("m"), "Accumulated permanent settlement (the sleeper's level, downwards positive)"),
            (VarId::Failed, "failed", VarType::Boolean, Variability::Discrete, None, "The settlement law has failed here (semi-analytical: stress reached sigma_u); the level is held"),
            (VarId::OutOfRange, "outOfRange", VarType::Boolean, Variability::Discrete, None, "The last load lay outside the law's validity range (e.g. Frohling: 60-132 MN/m)"),
        ];
        for (make, field, ty, variability, unit, desc) in per_sleeper.iter() {
            for i in 0..n {
                b.output(
                    format!("sleeper[{}].{field}", i + 1),
                    make(i),
                    *ty,
                    *variability,
                    *unit,
                    *desc,
                );
            }
        }
        b.output(
            "cycles",
            VarId::Cycles,
            VarType::Real,
            Variability::Discrete,
            Some("1"),
            "Load cycles applied so far",
        );
        b.output(
            "passages",
            VarId::Passages,
            VarType::Integer,
            Variability::Discrete,
            None,
            "Passages completed",
        );
        b.output(
            "settlementMean",
            VarId::SettlementMean,
            VarType::Real,
            Variability::Discrete,
            Some("m"),
            "Mean settlement over all sleepers",
        );
        b.output(
            "settlementMax",
            VarId::SettlementMax,
            VarType::Real,
            Variability::Discrete,
            Some("m"),
            "Maximum settlement over all sleepers",
        );
        b.output(
            "settlementStd",
            VarId::SettlementStd,
            VarType::Real,
            Variability::Discrete,
            Some("m"),
            "Standard deviation (population) of the settlement over all sleepers",
        );
        b.output(
            "failedSleepers",
            VarId::FailedSleepers,
            VarType::Integer,
            Variability::Discrete,
            None,
            "Sleepers at which the settlement law has failed",
        );
        b.output(
            "outOfRangeSleepers",
            VarId::OutOfRangeSleepers,
            VarType::Integer,
            Variability::Discrete,
            None,
            "Sleepers whose last load lay outside the law's validity range",
        );
        b.output(
            "lossOfContactSteps",
            VarId::LossOfContactSteps,
            VarType::Integer,
            Variability::Discrete,
            None,
            "Time steps of the last completed passage in which a wheel had lost contact",
        );
        // Added after the variables above, so their value references stay as they were.
        b.param(
            "solver.maxPassageWork",
            VarId::MaxPassageWork,
            "1",
            "Most work one passage may take, in DOF-steps (internal steps per passage x track DOFs integrated per step); parameters estimated above it are refused at fmi2ExitInitializationMode with the estimate",
            s.max_passage_work,
            c(1e6, 1e16),
            "2e9: about 26 s at the 12.9 ns per DOF-step measured for case study 1 (README), about a minute on a machine half as fast (dynamics module)",
        );
        b.push(
            "failure.continueRun",
            VarId::ContinueAfterFailure,
            VarType::Boolean,
            Causality::Parameter,
            Variability::Fixed,
            None,
            "After a track failure go on: the step returns fmi2OK, trackFailed is true, the failed sleepers are named in a Warning and their settlement is held (false: fmi2Discard and fmi2Terminated)",
            Some(Value::Boolean(d.continue_after_failure)),
            Range::Bool,
            "false: stop at a track failure, as FMI 2.0 masters expect (CONTRACT.md)",
        );
        b.output(
            "trackFailed",
            VarId::TrackFailed,
            VarType::Boolean,
            Variability::Discrete,
            None,
            "A track failure (settlement law failure or long loss of contact) has happened in this run",
        );
        let bytes = postcard::to_stdvec(d).unwrap_or_default();
        VarTable {
            vars: b.vars,
            n_sleepers: n,
            laws,
            params_digest: fnv1a64(&bytes, 0xcbf2_9ce4_8422_2325),
        }
    }

    pub fn get(&self, vr: u32) -> Option<&Variable> {
        self.vars.get(vr as usize)
    }

    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.vars.iter().find(|v| v.name == name)
    }

    /// Deterministic GUID of this table (names, references, types, causalities,
    /// variabilities, units, start values and ranges; so also the track and the sleeper
    /// count) and of the complete default parameters: two FNV-1a 64-bit hashes formatted as a
    /// UUID.
    pub fn guid(&self) -> String {
        let mut text = format!("{:016x}\n", self.params_digest);
        for v in &self.vars {
            let _ = writeln!(
                text,
                "{}|{}|{}|{}|{}|{}|{:?}|{:?}",
                v.name,
                v.vr,
                v.ty.as_str(),
                v.causality.as_str(),
                v.variability.as_str(),
                v.unit.as_deref().unwrap_or(""),
                v.start.map(start_bits),
                v.range
            );
        }
        let h1 = fnv1a64(text.as_bytes(), 0xcbf2_9ce4_8422_2325);
        let h2 = fnv1a64(text.as_bytes(), 0x6c62_272e_07bb_0142);
        format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            h1 >> 32,
            (h1 >> 16) & 0xffff,
            h1 & 0xffff,
            h2 >> 48,
            h2 & 0xffff_ffff_ffff
        )
    }
}

fn start_bits(v: Value) -> u64 {
    match v {
        Value::Real(x) => x.to_bits(),
        Value::Integer(i) => i as u64,
        Value::Boolean(b) => b as u64,
    }
}

/// `track.feedbackMode` number of a feedback mode.
fn feedback_code(f: FeedbackMode) -> i32 {
    match f {
        FeedbackMode::RailIrregularity => 0,
        FeedbackMode::SleeperBallast => 1,
    }
}

/// FNV-1a, 64 bit, with a given offset basis.
pub fn fnv1a64(bytes: &[u8], basis: u64) -> u64 {
    let mut h = basis;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Value of a Real variable now.
pub fn get_real(table: &VarTable, model: &Model, id: VarId) -> f64 {
    let p = model.params();
    let g = model.progress();
    match id {
        VarId::VehicleSpeed => p.vehicle.speed,
        VarId::AxleLoad => p.vehicle.axle_load,
        VarId::UnsprungMass => p.vehicle.unsprung_mass,
        VarId::BogieMass => p.vehicle.bogie_mass,
        VarId::BogiePitchInertia => p.vehicle.bogie_pitch_inertia,
        VarId::PrimaryStiffness => p.vehicle.primary_stiffness,
        VarId::PrimaryDamping => p.vehicle.primary_damping,
        VarId::Wheelbase => p.vehicle.wheelbase,
        VarId::SleeperSpacing => p.track.params.sleeper_spacing,
        VarId::RailBendingStiffness => p.track.params.rail_bending_stiffness,
        VarId::RailMass => p.track.params.rail_mass,
        VarId::PadStiffness => p.track.params.pad_stiffness,
        VarId::PadDamping => p.track.params.pad_damping,
        VarId::SleeperMass => p.track.params.sleeper_mass,
        VarId::BallastDamping => p.track.params.ballast_damping,
        VarId::SoffitArea => p.track.params.soffit_area,
        VarId::HertzConstant => p.vehicle.contact.hertz_constant,
        VarId::IrregularityScale => p.track.irregularity_scale,
        VarId::LawParam(k) => (table.laws[k].get)(&p.law_params),
        VarId::TimeStep => p.solver.time_step,
        VarId::LeadIn => p.solver.lead_in,
        VarId::LeadOut => p.solver.lead_out,
        VarId::WindowAhead => p.solver.window_ahead,
        VarId::WindowBehind => p.solver.window_behind,
        VarId::MaxPassageWork => p.solver.max_passage_work,
        VarId::CyclesPerPassage => model.inputs().cycles_per_passage,
        VarId::PassageDuration => model.passage_duration_if_built().unwrap_or(0.0),
        VarId::ContactForce(j) => model.contact_force(j),
        VarId::ContactForcePeak(j) => g.last_wheels[j].max_force,
        VarId::ContactForceMin(j) => g.last_wheels[j].min_force,
        VarId::SleeperStiffness(i) => p.track.stiffness[i],
        VarId::SettlementIncrement(i) => model.inputs().settlement_increment[i],
        VarId::SleeperForce(i) => model.sleeper_force(i),
        VarId::ForcePeak(i) => g.last_peaks[i].ballast_force,
        VarId::DeflectionPeak(i) => g.last_peaks[i].deflection,
        VarId::StressPeak(i) => g.last_peaks[i].ballast_stress,
        VarId::Settlement(i) => g.settlement[i],
        VarId::Cycles => g.cycles,
        VarId::SettlementMean => model.stats().mean,
        VarId::SettlementMax => model.stats().max,
        VarId::SettlementStd => model.stats().std,
        _ => f64::NAN,
    }
}

/// Value of an Integer variable now.
pub fn get_integer(table: &VarTable, model: &Model, id: VarId) -> i32 {
    let p = model.params();
    let sat = |v: usize| i32::try_from(v).unwrap_or(i32::MAX);
    match id {
        VarId::Law => p.law as i32,
        VarId::FeedbackMode => feedback_code(p.track.feedback),
        VarId::LawParam(k) => (table.laws[k].get)(&p.law_params) as i32,
        VarId::ElementsPerBay => sat(p.solver.elements_per_bay),
        VarId::RunInSleepers => sat(p.solver.run_in_sleepers),
        VarId::RunOutSleepers => sat(p.solver.run_out_sleepers),
        VarId::Passages => i32::try_from(model.progress().passages).unwrap_or(i32::MAX),
        VarId::FailedSleepers => sat(model.failed_sleepers()),
        VarId::OutOfRangeSleepers => sat(model.out_of_range_sleepers()),
        VarId::LossOfContactSteps => sat(model.progress().last_loss_of_contact_steps),
        _ => 0,
    }
}

/// Value of a Boolean variable now.
pub fn get_boolean(model: &Model, id: VarId) -> bool {
    match id {
        VarId::Failed(i) => model.progress().laws[i].failed,
        VarId::OutOfRange(i) => model.progress().laws[i].out_of_range,
        VarId::Window => model.params().solver.window,
        VarId::ContinueAfterFailure => model.params().continue_after_failure,
        VarId::TrackFailed => model.progress().track_failed,
        _ => false,
    }
}

/// Check `value` against `var`'s type and range (no effect on the model).
pub fn check(var: &Variable, value: Value) -> Result<()> {
    let ok = match (var.ty, value) {
        (VarType::Real, Value::Real(x)) => var.range.accepts_real(x),
        (VarType::Integer, Value::Integer(i)) => var.range.accepts_integer(i),
        (VarType::Boolean, Value::Boolean(_)) => var.range == Range::Bool,
        _ => {
            return Err(Error::invalid(
                &var.name,
                format!("{value:?}"),
                format!("a {} value", var.ty.as_str()),
            ))
        }
    };
    if ok {
        Ok(())
    } else {
        let shown = match value {
            Value::Real(x) => Num(x).to_string(),
            Value::Integer(i) => format!("{i}"),
            Value::Boolean(b) => format!("{b}"),
        };
        let unit = var
            .unit
            .as_deref()
            .map(|u| format!(" [{u}]"))
            .unwrap_or_default();
        Err(Error::invalid(
            &var.name,
            shown,
            format!("{}{unit}", var.range.describe()),
        ))
    }
}

/// Set a parameter or input (after [`check`]). Fixed parameters need a model that is not
/// running yet ([`Model::params_mut`] refuses otherwise).
pub fn set(table: &VarTable, model: &mut Model, var: &Variable, value: Value) -> Result<()> {
    check(var, value)?;
    let x = match value {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        Value::Boolean(b) => b as i32 as f64,
    };
    let i = match value {
        Value::Integer(i) => i,
        _ => 0,
    };
    match var.id {
        VarId::VehicleSpeed => return model.set_speed(x),
        VarId::CyclesPerPassage => {
            model.inputs_mut().cycles_per_passage = x;
            return Ok(());
        }
        VarId::SettlementIncrement(k) => {
            model.inputs_mut().settlement_increment[k] = x;
            return Ok(());
        }
        _ => {}
    }
    let p = model.params_mut().map_err(|_| {
        Error::invalid(
            &var.name,
            x,
            format!(
                "no change after initialization ({} is a fixed parameter)",
                var.name
            ),
        )
    })?;
    match var.id {
        VarId::AxleLoad => p.vehicle.axle_load = x,
        VarId::UnsprungMass => p.vehicle.unsprung_mass = x,
        VarId::BogieMass => p.vehicle.bogie_mass = x,
        VarId::BogiePitchInertia => p.vehicle.bogie_pitch_inertia = x,
        VarId::PrimaryStiffness => p.vehicle.primary_stiffness = x,
        VarId::PrimaryDamping => p.vehicle.primary_damping = x,
        VarId::Wheelbase => p.vehicle.wheelbase = x,
        VarId::SleeperSpacing => p.track.params.sleeper_spacing = x,
        VarId::RailBendingStiffness => p.track.params.rail_bending_stiffness = x,
        VarId::RailMass => p.track.params.rail_mass = x,
        VarId::PadStiffness => p.track.params.pad_stiffness = x,
        VarId::PadDamping => p.track.params.pad_damping = x,
        VarId::SleeperMass => p.track.params.sleeper_mass = x,
        VarId::BallastDamping => p.track.params.ballast_damping = x,
        VarId::SoffitArea => p.track.params.soffit_area = x,
        VarId::HertzConstant => p.vehicle.contact.hertz_constant = x,
        VarId::IrregularityScale => p.track.irregularity_scale = x,
        VarId::Law => p.law = LawKind::from_code(i)?,
        VarId::FeedbackMode => {
            p.track.feedback = match i {
                0 => FeedbackMode::RailIrregularity,
                1 => FeedbackMode::SleeperBallast,
                _ => {
                    return Err(Error::invalid(
                        &var.name,
                        i,
                        "0 (rail irregularity) or 1 (sleeper-ballast interface)",
                    ))
                }
            }
        }
        VarId::LawParam(k) => (table.laws[k].set)(&mut p.law_params, x),
        VarId::TimeStep => p.solver.time_step = x,
        VarId::ElementsPerBay => p.solver.elements_per_bay = i as usize,
        VarId::RunInSleepers => p.solver.run_in_sleepers = i as usize,
        VarId::RunOutSleepers => p.solver.run_out_sleepers = i as usize,
        VarId::LeadIn => p.solver.lead_in = x,
        VarId::LeadOut => p.solver.lead_out = x,
        VarId::Window => p.solver.window = matches!(value, Value::Boolean(true)),
        VarId::WindowAhead => p.solver.window_ahead = x,
        VarId::WindowBehind => p.solver.window_behind = x,
        VarId::MaxPassageWork => p.solver.max_passage_work = x,
        VarId::ContinueAfterFailure => {
            p.continue_after_failure = matches!(value, Value::Boolean(true))
        }
        VarId::SleeperStiffness(k) => p.track.stiffness[k] = x,
        _ => {
            return Err(Error::invalid(
                &var.name,
                x,
                format!(
                    "nothing: {} is a {} and cannot be set",
                    var.name,
                    var.causality.as_str()
                ),
            ))
        }
    }
    Ok(())
}

/// Parse a `NAME=VALUE` assignment against the table (CLI, scripts).
pub fn parse_assignment(table: &VarTable, text: &str) -> Result<(Variable, Value)> {
    let (name, value) = text.split_once('=').ok_or_else(|| {
        Error::invalid("--set", text, "NAME=VALUE with NAME a variable of the FMU")
    })?;
    let var = table
        .by_name(name.trim())
        .ok_or_else(|| {
            Error::invalid(
                "--set",
                name,
                "the name of a parameter or input of the FMU (see documentation/index.html)",
            )
        })?
        .clone();
    let value = value.trim();
    let parsed = match var.ty {
        VarType::Real => value.parse::<f64>().map(Value::Real).ok(),
        VarType::Integer => value.parse::<i32>().map(Value::Integer).ok(),
        VarType::Boolean => match value {
            "true" | "1" => Some(Value::Boolean(true)),
            "false" | "0" => Some(Value::Boolean(false)),
            _ => None,
        },
    };
    let parsed = parsed
        .ok_or_else(|| Error::invalid(&var.name, value, format!("a {} value", var.ty.as_str())))?;
    Ok((var, parsed))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::package::config_for;

    /// A valid value different from `start` within `range`.
    fn other(range: Range, start: f64) -> f64 {
        match range {
            Range::Closed(lo, hi) => {
                let m = 0.5 * (lo + hi);
                if m != start {
                    m
                } else {
                    0.75 * lo + 0.25 * hi
                }
            }
            Range::Interval { lo, hi, .. } => match (lo.is_finite(), hi.is_finite()) {
                (true, true) if 0.5 * (lo + hi) != start => 0.5 * (lo + hi),
                (true, true) => 0.75 * lo + 0.25 * hi,
                _ if start != 0.0 => start * 1.25,
                _ => 1.0,
            },
            Range::Int(lo, hi) => {
                if start as i32 != hi {
                    hi as f64
                } else {
                    lo as f64
                }
            }
            Range::Positive | Range::NonNegative | Range::Finite => start * 1.25 + 1.0,
            Range::Bool => 1.0 - start,
            Range::None => start,
        }
    }

    fn read(table: &VarTable, model: &Model, v: &Variable) -> f64 {
        match v.ty {
            VarType::Real => get_real(table, model, v.id),
            VarType::Integer => get_integer(table, model, v.id) as f64,
            VarType::Boolean => get_boolean(model, v.id) as i32 as f64,
        }
    }

    /// Each settable variable writes its own field, which its getter reads, and nothing else.
    #[test]
    fn set_and_get_dispatch_to_one_field_each() {
        let (config, _) = config_for("case1", "class91", 4, None).unwrap();
        let table = config.table();
        let settable: Vec<&Variable> = table
            .vars
            .iter()
            .filter(|v| v.settable_before_init())
            .collect();
        let base = Model::new(config.params.clone());
        let before: Vec<f64> = settable.iter().map(|v| read(&table, &base, v)).collect();
        for (k, v) in settable.iter().enumerate() {
            let start = before[k];
            let x = other(v.range, start);
            assert_ne!(x, start, "{}", v.name);
            let value = match v.ty {
                VarType::Real => Value::Real(x),
                VarType::Integer => Value::Integer(x as i32),
                VarType::Boolean => Value::Boolean(x != 0.0),
            };
            let mut m = Model::new(config.params.clone());
            set(&table, &mut m, v, value).unwrap_or_else(|e| panic!("{}: {e}", v.name));
            for (j, w) in settable.iter().enumerate() {
                let got = read(&table, &m, w);
                let want = if j == k { x } else { before[j] };
                assert_eq!(
                    got, want,
                    "after setting {} the variable {} reads {got}",
                    v.name, w.name
                );
            }
        }
    }
}
