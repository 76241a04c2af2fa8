//! Progress of long library work, without a terminal library: the caller's [`Progress`] makes
//! one [`Bar`] per piece of work (the CLI hands indicatif bars or log lines, the Python wheel
//! [`NoProgress`]). The work ticks the bar from any thread.

/// One bar of progress: `len` steps (given to [`Progress::bar`]) ticked by the work.
pub trait Bar: Sync {
    /// Advances by `n` steps.
    fn inc(&self, _n: u64) {}
    /// Sets the position (work resumed, or measured in other units).
    fn set_position(&self, _pos: u64) {}
    /// Names the step in progress.
    fn set_message(&self, _what: &str) {}
    /// The work is done: remove the bar.
    fn finish(&self) {}
}

/// The maker of progress bars that a caller hands to long work.
pub trait Progress: Sync {
    /// A new bar of `len` steps of `what`.
    fn bar(&self, len: u64, what: &str) -> Box<dyn Bar + '_>;
}

/// No progress at all (a bar that ignores its ticks).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoProgress;

impl Bar for NoProgress {}

impl Progress for NoProgress {
    fn bar(&self, _len: u64, _what: &str) -> Box<dyn Bar + '_> {
        Box::new(NoProgress)
    }
}
