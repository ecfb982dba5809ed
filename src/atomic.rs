//! Atomic writes: a result appears whole under its name or not at all. Each write goes to a
//! temporary file in the destination's directory (same file system), is flushed, then renamed
//! over the destination.

use std::io::Write;
use std::path::{Path, PathBuf};

/// Write `bytes` to `path` atomically (temporary file beside it, then rename).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let dir = parent_dir(path);
    let tmp = temp_name(&dir, path);
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Replace directory `dest` by a directory filled by `fill`, atomically from a reader's point
/// of view: `fill` writes into a fresh temporary directory beside `dest`; only when it succeeds
/// is the old `dest` moved aside and the new one renamed into place. On failure the previous
/// `dest` is left as it was.
pub fn replace_dir<E>(dest: &Path, fill: impl FnOnce(&Path) -> Result<(), E>) -> Result<(), E>
where
    E: From<std::io::Error>,
{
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
        std::fs::rename(dest, &old)?;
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
