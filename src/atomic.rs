//! Atomic writes: a result appears whole under its name or not at all. Each write goes to a
//! temporary file in the destination's directory (same file system), is flushed, then renamed
//! over the destination.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `bytes` to `path` atomically: a new temporary file beside it (created exclusively),
/// flushed, given the permissions of the file it replaces, renamed over it, and the directory
/// synced. A symbolic link at `path` is followed: its target is replaced, the link is kept.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    // Links are followed as the overwrite guard follows them (also a dangling one: its
    // target is created).
    let target = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            crate::paths::landing_place(path).ok_or_else(|| {
                std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!(
                        "{}: the link's target directory does not exist",
                        path.display()
                    ),
                )
            })?
        }
        _ => path.to_path_buf(),
    };
    let dir = parent_dir(&target);
    let tmp = temp_name(&dir, &target);
    let result = (|| {
        let mut f = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)?;
        f.write_all(bytes)?;
        if let Ok(old) = std::fs::metadata(&target) {
            f.set_permissions(old.permissions())?;
        }
        f.sync_all()?;
        std::fs::rename(&tmp, &target)?;
        sync_dir(&dir)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Make a rename in `dir` durable (a no-op where directories cannot be opened).
fn sync_dir(dir: &Path) -> std::io::Result<()> {
    match std::fs::File::open(dir) {
        Ok(d) => d.sync_all().or(Ok(())),
        Err(_) => Ok(()),
    }
}

/// Replace directory `dest` by a directory filled by `fill`: `fill` writes into a fresh
/// temporary directory beside `dest`; only when it succeeds is the old `dest` moved aside and
/// the new one renamed into place (two renames: for the instant between them `dest` is absent,
/// but no reader ever sees a half-written one). On failure the previous `dest` is left as it
/// was.
pub fn replace_dir<E>(dest: &Path, fill: impl FnOnce(&Path) -> Result<(), E>) -> Result<(), E>
where
    E: From<std::io::Error>,
{
    // An existing destination is resolved first: a symbolic link is followed (the directory it
    // points to is replaced, the link kept) and `.` or `..` name a real directory to rename.
    let resolved;
    let dest = if dest.exists() {
        resolved = std::fs::canonicalize(dest)?;
        resolved.as_path()
    } else {
        dest
    };
    let parent = parent_dir(dest);
    std::fs::create_dir_all(&parent)?;
    let tmp = temp_name(&parent, dest);
    std::fs::create_dir(&tmp)?;
    if let Err(e) = fill(&tmp) {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    let old = if dest.exists() {
        let old = temp_name(&parent, &dest.with_extension("old"));
        if let Err(e) = std::fs::rename(dest, &old) {
            let _ = std::fs::remove_dir_all(&tmp);
            return Err(e.into());
        }
        Some(old)
    } else {
        None
    };
    if let Err(e) = std::fs::rename(&tmp, dest) {
        if let Some(old) = &old {
            let _ = std::fs::rename(old, dest);
        }
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e.into());
    }
    if let Some(old) = old {
        let _ = std::fs::remove_dir_all(old);
    }
    Ok(())
}

fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A name in `dir` that no other writer uses: `.<file name>.tmp-<pid>-<counter>`.
fn temp_name(dir: &Path, path: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicU64, Ordering};
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    dir.join(format!(".{name}.tmp-{}-{n}", std::process::id()))
}
