//! Outputs never overwrite inputs: the same file by any name, and directories holding inputs.

use std::os::unix::fs::symlink;
use std::path::Path;
use towfish_opt::paths::{Input, OutputKind, OverwriteError, refuse_overwrite};

fn problem_in(dir: &Path) -> Vec<Input> {
    let path = dir.join("problem.toml");
    std::fs::write(&path, "name = \"mine\"\n").unwrap();
    Input::of_problem(Some(&path))
}

#[track_caller]
fn refused(inputs: &[Input], out: &Path, kind: OutputKind) -> OverwriteError {
    refuse_overwrite(inputs, "--out", out, kind).expect_err("refused")
}

#[test]
fn the_input_by_any_name_is_refused_and_named() {
    let dir = tempfile::tempdir().unwrap();
    let inputs = problem_in(dir.path());
    let input = &inputs[0].path;
    let e = refused(&inputs, input, OutputKind::File);
    let msg = e.to_string();
    assert!(
        msg.contains("--out")
            && msg.contains("is the problem file")
            && msg.contains("problem.toml"),
        "{msg}"
    );
    // Through `..`, a symbolic link, a chain of them, a link to its directory, a hard link.
    std::fs::create_dir(dir.path().join("sub")).unwrap();
    let dotted = dir.path().join("sub/../problem.toml");
    let link = dir.path().join("link.csv");
    symlink(input, &link).unwrap();
    let chain = dir.path().join("chain.csv");
    symlink("link.csv", &chain).unwrap();
    let dir_link = dir.path().join("dirlink");
    symlink(dir.path(), &dir_link).unwrap();
    let hard = dir.path().join("hard.csv");
    std::fs::hard_link(input, &hard).unwrap();
    for out in [dotted, link, chain, dir_link.join("problem.toml"), hard] {
        assert!(
            matches!(
                refused(&inputs, &out, OutputKind::File),
                OverwriteError::SameFile { .. }
            ),
            "{}",
            out.display()
        );
    }
    assert_eq!(std::fs::read_to_string(input).unwrap(), "name = \"mine\"\n");
}

#[test]
fn other_files_new_files_and_dangling_links_are_allowed() {
    let dir = tempfile::tempdir().unwrap();
    let inputs = problem_in(dir.path());
    let other = dir.path().join("other.csv");
    std::fs::write(&other, "x").unwrap();
    let dangling = dir.path().join("dangling.csv");
    symlink("nowhere/new.csv", &dangling).unwrap();
    for out in [
        other,
        dir.path().join("new.csv"),
        dir.path().join("missing-dir/new.csv"),
        dangling,
    ] {
        refuse_overwrite(&inputs, "--csv", &out, OutputKind::File)
            .unwrap_or_else(|e| panic!("{}: {e}", out.display()));
    }
    // An input that does not exist is left to the reader to report.
    let missing = Input::of_problem(Some(&dir.path().join("missing.toml")));
    refuse_overwrite(
        &missing,
        "--csv",
        &dir.path().join("missing.toml"),
        OutputKind::File,
    )
    .unwrap();
}

#[test]
fn a_directory_holding_the_input_at_any_depth_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let deep = dir.path().join("report/figures");
    std::fs::create_dir_all(&deep).unwrap();
    let inputs = problem_in(&deep);
    let link = dir.path().join("report-link");
    symlink(dir.path().join("report"), &link).unwrap();
    for out in [
        dir.path().to_path_buf(),
        dir.path().join("report"),
        deep.clone(),
        link,
    ] {
        let e = refused(&inputs, &out, OutputKind::Directory);
        assert!(
            matches!(e, OverwriteError::ContainsInput { .. }),
            "{}: {e}",
            out.display()
        );
        assert!(e.to_string().contains("contains the problem file"), "{e}");
    }
    // The input itself as the directory; a sibling directory is fine.
    assert!(matches!(
        refused(&inputs, &inputs[0].path, OutputKind::Directory),
        OverwriteError::SameFile { .. }
    ));
    std::fs::create_dir(dir.path().join("elsewhere")).unwrap();
    refuse_overwrite(
        &inputs,
        "--out",
        &dir.path().join("elsewhere"),
        OutputKind::Directory,
    )
    .unwrap();
}

#[test]
fn without_a_problem_file_the_builtin_source_is_the_input() {
    let inputs = Input::of_problem(None);
    assert_eq!(
        inputs.len(),
        1,
        "the repository's problems/kim2020.toml exists"
    );
    assert!(inputs[0].path.ends_with("problems/kim2020.toml"));
    let e = refused(&inputs, &inputs[0].path, OutputKind::File);
    assert!(e.to_string().contains("built-in problem"), "{e}");
    let problems = inputs[0].path.parent().unwrap();
    assert!(matches!(
        refused(&inputs, problems, OutputKind::Directory),
        OverwriteError::ContainsInput { .. }
    ));
}
