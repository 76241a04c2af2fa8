//! What the subcommands share: range syntax, atomic writes, JSON on stdout, thread pools,
//! progress bars (and their hook for library work) and the mapping from errors to exit codes.

use anyhow::Result;
use std::io::{IsTerminal, Write};
use std::process::ExitCode;

/// Bad input from the user (a file, a flag value): exit code 2, message on stderr. The
/// library's type, so that bad input found inside `ahv::outputs` or `ahv::reproduce` maps to the
/// same exit code.
pub(crate) use ahv::error::{input_error, pipeline_error};

/// Prints the error chain once on stderr and picks the exit code: 2 when any cause is an
/// `ahv::error::InputError`, else 1.
pub(crate) fn report_error(err: &anyhow::Error) -> ExitCode {
    let mut stderr = std::io::stderr().lock();
    let _ = write!(stderr, "error: {err}");
    for cause in err.chain().skip(1) {
        let _ = write!(stderr, "\n  caused by: {cause}");
    }
    let _ = writeln!(stderr);
    if ahv::error::is_input(err) {
        ExitCode::from(2)
    } else {
        ExitCode::from(1)
    }
}

/// Parses the sweep-axis syntax of INTERFACE.md: `START:STOP:STEP` (STOP included when it lies
/// on the grid, to 1e-9 of a step), a single value `6`, or a comma list `5,6,7`.
/// `name` is the flag, used in error messages.
pub(crate) fn parse_range(name: &str, text: &str) -> Result<Vec<f64>> {
    let bad = |why: &str| input_error(format!("--{name} {text:?}: {why}"));
    let num = |s: &str| -> Result<f64> {
        let v: f64 = s
            .trim()
            .parse()
            .map_err(|_| bad(&format!("{s:?} is not a number")))?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(bad("values must be finite"))
        }
    };
    let text_t = text.trim();
    if text_t.is_empty() {
        return Err(bad("empty range"));
    }
    if text_t.contains(':') {
        let parts: Vec<&str> = text_t.split(':').collect();
        if parts.len() != 3 {
            return Err(bad("expected START:STOP:STEP"));
        }
        let (start, stop, step) = (num(parts[0])?, num(parts[1])?, num(parts[2])?);
        if step <= 0.0 {
            return Err(bad("STEP must be > 0"));
        }
        if stop < start {
            return Err(bad("STOP must be >= START"));
        }
        if ((stop - start) / step + 1e-9).floor() > 10_000_000.0 {
            return Err(bad("more than 1e7 values on one axis"));
        }
        // Values from the index, never by accumulation (deterministic, no drift).
        Ok(ahv::pipeline::range(start, stop, step))
    } else {
        text_t.split(',').map(num).collect()
    }
}

/// Whether `--preset` asks for the paper's grid (`paper`, the only preset); any other name is
/// an input error.
pub(crate) fn paper_preset(preset: Option<&str>) -> Result<bool> {
    match preset {
        None => Ok(false),
        Some("paper") => Ok(true),
        Some(other) => Err(input_error(format!(
            "--preset {other:?}: the only preset is \"paper\""
        ))),
    }
}

/// One sweep axis: the user's `--name` text, else the paper preset's grid, else the plain
/// default; an error naming the flag when none applies.
pub(crate) fn sweep_axis(
    name: &str,
    given: &Option<String>,
    paper: bool,
    paper_default: &str,
    plain_default: Option<&str>,
) -> Result<Vec<f64>> {
    match (given, paper, plain_default) {
        (Some(t), _, _) => parse_range(name, t),
        (None, true, _) => parse_range(name, paper_default),
        (None, false, Some(d)) => parse_range(name, d),
        (None, false, None) => Err(input_error(format!(
            "--{name} is required (or use --preset paper)"
        ))),
    }
}

/// Writes `bytes` to `path` atomically (`ahv::outputs::write_file`: a temporary file in the
/// same folder, fsync, rename). An interrupted run never leaves a truncated file under the final
/// name.
pub(crate) use ahv::outputs::write_file as atomic_write;

/// Prints exactly one JSON object (pretty, trailing newline) on stdout.
pub(crate) fn print_json(value: &serde_json::Value) -> Result<()> {
    let mut out = std::io::stdout().lock();
    serde_json::to_writer_pretty(&mut out, value)?;
    writeln!(out)?;
    Ok(())
}

/// Writes a line of text on stdout (the CLI's only way to print, so the lint stays on).
/// Prints each of `warnings` to stderr as `warning: ...` (stdout stays the report, JSON or
/// text); a closed stderr is ignored.
pub(crate) fn warn<W: std::fmt::Display>(warnings: impl IntoIterator<Item = W>) {
    use std::io::Write as _;
    let mut err = std::io::stderr().lock();
    for w in warnings {
        let _ = writeln!(err, "warning: {w}");
    }
}

pub(crate) fn print_text(text: &str) -> Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    if !text.ends_with('\n') {
        writeln!(out)?;
    }
    Ok(())
}

/// A local rayon pool with `threads` workers (`None`: all cores; the library's check). The
/// CLI never builds the global pool; it runs its sweeps inside `pool.install(..)`.
pub(crate) use ahv::request::thread_pool;

static QUIET: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Sets `--quiet` (no progress of any kind on stderr).
pub(crate) fn set_quiet(quiet: bool) {
    QUIET.store(quiet, std::sync::atomic::Ordering::Relaxed);
}

/// Seconds between two progress lines when stderr is not a terminal.
const LINE_EVERY_S: f64 = 5.0;

/// Progress of long work on stderr: an indicatif bar with an estimate on a terminal; a line
/// `WHAT: POS/LEN (P %), T s elapsed, about R s left` every [`LINE_EVERY_S`] seconds otherwise
/// (logs, CI), so work shorter than that prints nothing; nothing with `--quiet`. `Sync`: the
/// rayon workers tick it.
pub(crate) struct Progress {
    bar: Option<indicatif::ProgressBar>,
    line: Option<Line>,
}

struct Line {
    what: String,
    len: u64,
    pos: std::sync::atomic::AtomicU64,
    start: std::time::Instant,
    /// Seconds after `start` of the last line (or of the start).
    last_s: std::sync::Mutex<f64>,
}

impl Progress {
    /// Advances by `n`.
    pub(crate) fn inc(&self, n: u64) {
        if let Some(b) = &self.bar {
            b.inc(n);
        }
        if let Some(l) = &self.line {
            let pos = l.pos.fetch_add(n, std::sync::atomic::Ordering::Relaxed) + n;
            l.maybe_print(pos);
        }
    }

    /// Sets the position (work resumed from disk).
    pub(crate) fn set_position(&self, pos: u64) {
        if let Some(b) = &self.bar {
            b.set_position(pos);
        }
        if let Some(l) = &self.line {
            l.pos.store(pos, std::sync::atomic::Ordering::Relaxed);
            l.maybe_print(pos);
        }
    }

    /// Names the step in progress (the bar's label).
    pub(crate) fn set_message(&self, what: &str) {
        if let Some(b) = &self.bar {
            b.set_message(what.to_string());
        }
    }

    /// Removes the bar (the lines stay in the log).
    pub(crate) fn finish_and_clear(&self) {
        if let Some(b) = &self.bar {
            b.finish_and_clear();
        }
    }
}

impl Line {
    fn maybe_print(&self, pos: u64) {
        let t = self.start.elapsed().as_secs_f64();
        let Ok(mut last) = self.last_s.try_lock() else {
            return;
        };
        if t - *last < LINE_EVERY_S {
            return;
        }
        *last = t;
        let frac = if self.len > 0 {
            (pos as f64 / self.len as f64).min(1.0)
        } else {
            0.0
        };
        let left = if frac > 0.0 {
            format!(", about {:.0} s left", t * (1.0 - frac) / frac)
        } else {
            String::new()
        };
        let mut err = std::io::stderr().lock();
        let _ = writeln!(
            err,
            "{}: {pos}/{} ({:.1} %), {t:.0} s elapsed{left}",
            self.what,
            self.len,
            100.0 * frac
        );
    }
}

/// The [`Progress`] of `len` steps of `what`, on stderr.
pub(crate) fn progress_bar(len: u64, what: &str) -> Progress {
    if QUIET.load(std::sync::atomic::Ordering::Relaxed) {
        return Progress {
            bar: None,
            line: None,
        };
    }
    if std::io::stderr().is_terminal() {
        let pb = indicatif::ProgressBar::new(len);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{msg:>12} [{elapsed_precise}] {wide_bar} {pos}/{len} ({eta})",
        ) {
            pb.set_style(style);
        }
        pb.set_message(what.to_string());
        Progress {
            bar: Some(pb),
            line: None,
        }
    } else {
        Progress {
            bar: None,
            line: Some(Line {
                what: what.to_string(),
                len,
                pos: std::sync::atomic::AtomicU64::new(0),
                start: std::time::Instant::now(),
                last_s: std::sync::Mutex::new(0.0),
            }),
        }
    }
}

/// Formats a float for CSV/JSON text: shortest round-trip `Display`, `None` an empty cell.
pub(crate) use ahv::outputs::dynamics::fmt_opt;

/// The CLI's progress hook for library work: each bar is a [`progress_bar`] (indicatif on a
/// terminal, a line every few seconds otherwise, nothing with `--quiet`).
pub(crate) struct CliProgress;

impl ahv::progress::Progress for CliProgress {
    fn bar(&self, len: u64, what: &str) -> Box<dyn ahv::progress::Bar + '_> {
        Box::new(progress_bar(len, what))
    }
}

impl ahv::progress::Bar for Progress {
    fn inc(&self, n: u64) {
        Progress::inc(self, n);
    }
    fn set_position(&self, pos: u64) {
        Progress::set_position(self, pos);
    }
    fn set_message(&self, what: &str) {
        Progress::set_message(self, what);
    }
    fn finish(&self) {
        self.finish_and_clear();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_syntax() {
        assert_eq!(
            parse_range("mach", "5:7:0.5").unwrap(),
            vec![5.0, 5.5, 6.0, 6.5, 7.0]
        );
        assert_eq!(parse_range("mach", "6").unwrap(), vec![6.0]);
        assert_eq!(parse_range("mach", "5,6,7").unwrap(), vec![5.0, 6.0, 7.0]);
        assert_eq!(parse_range("a", "-2:10:1").unwrap().len(), 13);
        assert_eq!(parse_range("a", "0:1:0.3").unwrap().len(), 4);
        assert!(parse_range("a", "0:1:0").is_err());
        assert!(parse_range("a", "x").is_err());
        assert!(parse_range("a", "1:0:1").is_err());
        assert!(parse_range("a", "nan").is_err());
    }

    #[test]
    fn atomic_write_replaces() {
        let dir = std::env::temp_dir().join(format!("ahv-util-{}", std::process::id()));
        let p = dir.join("x.txt");
        atomic_write(&p, b"one").unwrap();
        atomic_write(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        std::fs::remove_dir_all(&dir).ok();
    }
}
