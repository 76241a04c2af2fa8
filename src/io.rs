//! The front ends' file output: the one atomic write of the workspace (libraries take and
//! return values; the CLI and the Python wheel write files through this function).

use std::io::Write;
use std::path::{Path, PathBuf};

/// Writes `bytes` to `path` atomically: a temporary file in the same folder (created if
/// missing), flushed to disk, then renamed over `path`. An interrupted run never leaves a
/// truncated file under the final name; on failure the temporary file is removed.
///
/// A process killed between the two steps leaves its temporary `.NAME.tmp-PID`: the next write
/// to the same path removes every such file of a process that no longer runs (on Linux, where
/// `/proc/PID` tells; elsewhere they stay).
///
/// # Errors
/// The I/O error of the step that failed, with the path involved in its message; an
/// `InvalidInput` error when `path` names no file (`""`, `"dir/.."`).
pub fn atomic_write(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let with_path = |what: &str, p: &Path, e: std::io::Error| {
        std::io::Error::new(e.kind(), format!("{what} {}: {e}", p.display()))
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path.file_name().ok_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("{} is not a file path", path.display()),
        )
    })?;
    std::fs::create_dir_all(&dir).map_err(|e| with_path("creating folder", &dir, e))?;
    remove_stale_temporaries(&dir, &name.to_string_lossy());
    let tmp = dir.join(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let written = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()
    })();
    if let Err(e) = written {
        let _ = std::fs::remove_file(&tmp);
        return Err(with_path("writing", &tmp, e));
    }
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        with_path("renaming into", path, e)
    })
}

/// Removes `dir/.NAME.tmp-PID` of every PID that is not a running process (Linux `/proc`);
/// best effort: an error leaves the file.
fn remove_stale_temporaries(dir: &Path, name: &str) {
    if !Path::new("/proc/self").exists() {
        return;
    }
    let prefix = format!(".{name}.tmp-");
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name();
        let Some(pid) = file.to_str().and_then(|f| f.strip_prefix(&prefix)) else {
            continue;
        };
        let Ok(pid) = pid.parse::<u32>() else {
            continue;
        };
        if pid != std::process::id() && !Path::new(&format!("/proc/{pid}")).exists() {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::atomic_write;

    #[test]
    #[cfg(target_os = "linux")]
    fn stale_temporaries_of_dead_processes_go_on_the_next_write() {
        let dir = std::env::temp_dir().join(format!("ahv-io-stale-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        // A process that ran and ended: its PID names no running process.
        let mut child = std::process::Command::new("true").spawn().unwrap();
        let dead = child.id();
        child.wait().unwrap();
        let stale = dir.join(format!(".x.csv.tmp-{dead}"));
        // PID 1 always runs: its temporary is another writer's, in flight, and stays.
        let live = dir.join(".x.csv.tmp-1");
        let other = dir.join(format!(".y.csv.tmp-{dead}"));
        for p in [&stale, &live, &other] {
            std::fs::write(p, b"partial").unwrap();
        }
        atomic_write(&dir.join("x.csv"), b"done").unwrap();
        assert!(!stale.exists(), "the dead process's temporary is left");
        assert!(live.exists() && other.exists());
        assert_eq!(std::fs::read(dir.join("x.csv")).unwrap(), b"done");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn replaces_creates_folders_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("ahv-io-{}", std::process::id()));
        let p = dir.join("sub").join("x.txt");
        atomic_write(&p, b"one").unwrap();
        atomic_write(&p, b"two").unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), b"two");
        let names: Vec<_> = std::fs::read_dir(dir.join("sub"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("x.txt")]);
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_path_without_a_file_name_is_invalid_input() {
        let e = atomic_write(std::path::Path::new(".."), b"x").unwrap_err();
        assert_eq!(e.kind(), std::io::ErrorKind::InvalidInput);
    }

    #[test]
    fn a_failed_write_keeps_the_old_file() {
        let dir = std::env::temp_dir().join(format!("ahv-io-keep-{}", std::process::id()));
        let p = dir.join("x.txt");
        atomic_write(&p, b"old").unwrap();
        // A folder where the file should go: the rename fails, the old content stays.
        let target = dir.join("d");
        std::fs::create_dir_all(target.join("inner")).unwrap();
        assert!(atomic_write(&target, b"new").is_err());
        assert_eq!(std::fs::read(&p).unwrap(), b"old");
        assert!(
            std::fs::read_dir(&dir).unwrap().all(|e| !e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .contains(".tmp-"))
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}
