//! The settlement laws' constants as FMU parameters, taken from the laws' own spec table
//! ([`crate::settlement::law_parameters`]), so a constant added there appears in the FMU
//! (modelDescription.xml, documentation, get/set) with its name, unit, range and source.

use crate::settlement::{law_parameters, LawParamSpec, LawParams};

use super::vars::{Range, VarType};

/// One law constant as an FMU parameter.
#[derive(Debug, Clone)]
pub struct LawEntry {
    /// Structured FMU name, e.g. `settlement.semi.sigmaU`.
    pub name: String,
    /// Real, or Integer for a selector or a count.
    pub ty: VarType,
    pub unit: Option<String>,
    pub description: String,
    /// Where the default comes from.
    pub source: String,
    pub range: Range,
    pub get: fn(&LawParams) -> f64,
    pub set: fn(&mut LawParams, f64),
}

fn entry(s: &LawParamSpec) -> LawEntry {
    let (ty, range) = if s.integer {
        let lo = if s.min_exclusive {
            s.min.floor() + 1.0
        } else {
            s.min.ceil()
        };
        let hi = if s.max_exclusive {
            s.max.ceil() - 1.0
        } else {
            s.max.floor()
        };
        let clamp = |x: f64| x.clamp(i32::MIN as f64, i32::MAX as f64) as i32;
        (VarType::Integer, Range::Int(clamp(lo), clamp(hi)))
    } else {
        (
            VarType::Real,
            Range::Interval {
                lo: s.min,
                hi: s.max,
                lo_open: s.min_exclusive,
                hi_open: s.max_exclusive,
            },
        )
    };
    LawEntry {
        name: s.name.to_string(),
        ty,
        unit: if s.integer {
            None
        } else {
            Some(s.unit.to_string())
        },
        description: s.description.to_string(),
        source: s.source.to_string(),
        range,
        get: s.get,
        set: s.set,
    }
}

/// Every law constant, in the laws' own order.
pub fn entries() -> Vec<LawEntry> {
    law_parameters().iter().map(entry).collect()
}
