//! The command-line tool `kayak`: a reader that closes the pipe early (`kayak crba | head`)
//! ends it quietly, `crba` works without `--q`, and Boolean `--set` values are accepted in
//! any case.

use std::process::{Command, Stdio};

const KAYAK: &str = env!("CARGO_BIN_EXE_kayak");

fn closed_pipe(args: &[&str]) {
    let mut child = Command::new(KAYAK)
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // the reader goes away before reading anything
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{args:?}: {:?} {stderr}", out.status);
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    assert!(!stderr.contains("Broken pipe"), "{args:?}: {stderr}");
}

#[test]
fn a_closed_pipe_ends_the_tool_quietly() {
    closed_pipe(&["crba"]);
    // more output than a pipe holds: the write itself meets the closed pipe
    closed_pipe(&["kinematics", "--cycles", "2"]);
}

#[test]
fn crba_without_q_is_the_start_pose_and_q_needs_23_values() {
    let out = Command::new(KAYAK).arg("crba").output().unwrap();
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = v["mass_matrix"].as_array().unwrap();
    assert_eq!(m.len(), 23);
    let out = Command::new(KAYAK)
        .args(["crba", "--q", "0.35,0"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--q needs 23 values, got 2"));
    let zeros = std::iter::once("0.35")
        .chain(std::iter::repeat_n("0", 22))
        .collect::<Vec<_>>()
        .join(",");
    let out = Command::new(KAYAK)
        .args(["crba", "--q", &zeros])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn boolean_sets_are_accepted_in_any_case() {
    let dir = crate::common::TempDir::new("cli");
    let export = |name: &str, set: Option<&str>| {
        let path = dir.path().join(name);
        let mut c = Command::new(KAYAK);
        c.args(["biomod", "--output", path.to_str().unwrap()]);
        if let Some(s) = set {
            c.args(["--set", s]);
        }
        let out = c.output().unwrap();
        assert!(
            out.status.success(),
            "{set:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read_to_string(path).unwrap()
    };
    let male = export("m.bioMod", None);
    let female = export("f.bioMod", Some("athlete.female=true"));
    assert_ne!(male, female);
    for spelling in ["True", "TRUE", "1"] {
        let s = format!("athlete.female={spelling}");
        assert_eq!(export("x.bioMod", Some(&s)), female, "{spelling}");
    }
    assert_eq!(export("y.bioMod", Some("athlete.female=False")), male);
    let out = Command::new(KAYAK)
        .args([
            "biomod",
            "--output",
            "/dev/null",
            "--set",
            "athlete.female=yes please",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
}
