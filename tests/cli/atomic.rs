//! Atomic writes keep what they replace: permissions, symbolic links, other files.

use std::os::unix::fs::PermissionsExt;
use towfish_opt::atomic::{replace_dir, write_atomic};

#[test]
fn write_atomic_keeps_permissions_and_follows_symlinks() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("gains.toml");
    std::fs::write(&file, "old").unwrap();
    std::fs::set_permissions(&file, std::fs::Permissions::from_mode(0o600)).unwrap();
    write_atomic(&file, b"new").unwrap();
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "new");
    assert_eq!(
        std::fs::metadata(&file).unwrap().permissions().mode() & 0o777,
        0o600
    );
    let link = dir.path().join("link.toml");
    std::os::unix::fs::symlink(&file, &link).unwrap();
    write_atomic(&link, b"via link").unwrap();
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink(),
        "the link stays a link"
    );
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "via link");
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "no temporary files left: {names:?}");
}

#[test]
fn replace_dir_keeps_the_old_directory_when_filling_fails() {
    let dir = tempfile::tempdir().unwrap();
    let dest = dir.path().join("report");
    replace_dir(&dest, |d| std::fs::write(d.join("a"), "1")).unwrap();
    let err = replace_dir(&dest, |d| {
        std::fs::write(d.join("a"), "2")?;
        Err(std::io::Error::other("boom"))
    });
    assert!(err.is_err());
    assert_eq!(std::fs::read_to_string(dest.join("a")).unwrap(), "1");
    replace_dir(&dest, |d| std::fs::write(d.join("b"), "3")).unwrap();
    assert!(!dest.join("a").exists() && dest.join("b").exists());
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary directories left"
    );
}
