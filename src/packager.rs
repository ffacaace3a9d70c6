//! The master's [`Packager`] over the FMU crate's packager (what `tracksettle package` runs),
//! so `tracksettle run`/`study` build FMUs for other tracks in process.

use std::path::{Path, PathBuf};

use tracksettle_fmu::package::{config_for, package_fmu};
use tracksettle_master::session::Packager;

use crate::{Error, Result};

/// File name of the FMU's shared library as cargo builds it (crates/fmi2, the cdylib).
pub const FMU_LIBRARY: &str = "libtracksettle_fmi2.so";

/// Builds FMUs with the default vehicle and law (`tracksettle package --track FILE`) around
/// the cdylib at `binary`.
#[derive(Debug, Clone)]
pub struct FmuPackager {
    pub binary: PathBuf,
}

impl FmuPackager {
    pub fn new(binary: impl Into<PathBuf>) -> Self {
        Self {
            binary: binary.into(),
        }
    }
}

fn track_arg(track: &Path) -> Result<&str> {
    track
        .to_str()
        .ok_or_else(|| Error::input(track.display(), "the track file's path is not UTF-8"))
}

impl Packager for FmuPackager {
    fn track_stiffness(&self, track: &Path) -> Result<Vec<f64>> {
        let text = std::fs::read_to_string(track).map_err(|e| {
            Error::input(track.display(), format!("cannot read the track file: {e}"))
        })?;
        crate::track::parse_stiffness_csv(&text, &track.display().to_string())
    }

    fn package(&self, track: &Path, out: &Path) -> Result<()> {
        let (config, track_file) = config_for(track_arg(track)?, "class91", 4, None)?;
        package_fmu(out, &config, track_file, &self.binary)
    }
}
