//! SIGINT and SIGTERM during a run: the handlers only set flags (no code runs in a signal
//! handler); the runner polls one of them between control steps and stops, and the command then
//! writes what finished and exits 130 (SIGINT) or 143 (SIGTERM). A second signal while the run is
//! winding down ends the process at once with that status (the outputs are written atomically,
//! so even that leaves no half-written file).

use super::CliError;
use signal_hook::consts::{SIGINT, SIGTERM};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// The flags the signal handlers set, installed for the rest of the process.
pub struct Interrupts {
    /// Set by either signal: what the runner polls.
    any: Arc<AtomicBool>,
    /// Set by SIGINT.
    int: Arc<AtomicBool>,
}

/// Exit status after SIGINT (128 + 2).
const EXIT_SIGINT: i32 = 130;
/// Exit status after SIGTERM (128 + 15).
const EXIT_SIGTERM: i32 = 143;

impl Interrupts {
    /// Installs the handlers of SIGINT and SIGTERM.
    ///
    /// # Errors
    /// [`CliError::Signals`] if a handler cannot be installed.
    pub fn install() -> Result<Self, CliError> {
        let any = Arc::new(AtomicBool::new(false));
        let int = Arc::new(AtomicBool::new(false));
        let install = || -> std::io::Result<()> {
            for (signal, code) in [(SIGINT, EXIT_SIGINT), (SIGTERM, EXIT_SIGTERM)] {
                // Registered first, so it sees the flag as the previous signal left it.
                signal_hook::flag::register_conditional_shutdown(signal, code, Arc::clone(&any))?;
                signal_hook::flag::register(signal, Arc::clone(&any))?;
            }
            signal_hook::flag::register(SIGINT, Arc::clone(&int))?;
            Ok(())
        };
        install().map_err(CliError::Signals)?;
        Ok(Self { any, int })
    }

    /// The flag a signal sets, for [`swarmslam_envs::runner::RunOptions::cancel`].
    pub fn flag(&self) -> Arc<AtomicBool> {
        Arc::clone(&self.any)
    }

    /// The signal received, if any, as its name and the exit status it calls for.
    pub fn received(&self) -> Option<(&'static str, u8)> {
        if !self.any.load(Ordering::Relaxed) {
            None
        } else if self.int.load(Ordering::Relaxed) {
            Some(("SIGINT", 130))
        } else {
            Some(("SIGTERM", 143))
        }
    }
}
