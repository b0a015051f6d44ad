//! The C example and a C++ user of the header compile against `libgraspar.a` and run.

use std::path::{Path, PathBuf};
use std::process::Command;

/// `target/<profile>`, after building `libgraspar.a` there: cargo builds only the rlib for an
/// integration test, so the test asks for the C library itself (a no-op when it is current).
fn lib_dir() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            // the test executable is target/<profile>/deps/<name>: build the library for
            // the same profile (`cargo test --release` links the release library)
            let exe = std::env::current_exe().unwrap();
            let dir = exe.parent().unwrap().parent().unwrap().to_path_buf();
            let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
            let mut build = Command::new(cargo);
            build.args(["build", "--quiet", "-p", "graspar_capi", "--lib"]);
            if dir.file_name().is_some_and(|n| n == "release") {
                build.arg("--release");
            }
            let status = build
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .status()
                .expect("cargo runs");
            assert!(status.success(), "cargo build -p graspar_capi failed");
            dir
        })
        .clone()
}

fn build(compiler: &str, source: &str, out: &Path) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let status = Command::new(compiler)
        .args(["-Wall", "-Wextra", "-Werror", "-O1"])
        .arg("-I")
        .arg(root.join("capi/include"))
        .arg(root.join(source))
        .arg(lib_dir().join("libgraspar.a"))
        .args(["-lm", "-lpthread", "-ldl", "-o"])
        .arg(out)
        .status()
        .unwrap_or_else(|e| panic!("cannot run {compiler}: {e}"));
    assert!(status.success(), "{compiler} failed on {source}");
}

#[test]
fn c_example_plans_the_builtin_egg() {
    let exe = std::env::temp_dir().join(format!("graspar_plan_contour_{}", std::process::id()));
    build("cc", "examples/c/plan_contour.c", &exe);
    let out = Command::new(&exe).output().unwrap();
    let _ = std::fs::remove_file(&exe);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(' ').collect();
    assert_eq!(head[0], "grasps");
    let n: usize = head[1].parse().unwrap();
    assert!(n >= 1, "{text}");
    assert_eq!(head[3], "0", "the egg has a usable grasp: {text}");
    // every grasp line: δ inside the gripper's limits for the best, θ in [0, 2π/3)
    for (i, line) in lines.by_ref().take(n).enumerate() {
        let f: Vec<&str> = line.split(' ').collect();
        assert_eq!(f[0], "grasp");
        assert_eq!(f[1], i.to_string());
        let theta: f64 = f[4].parse().unwrap();
        assert!(
            (0.0..2.0 * std::f64::consts::PI / 3.0).contains(&theta),
            "{line}"
        );
    }
    assert_eq!(lines.next().unwrap(), "out of range: status 9");
    assert!(lines.next().unwrap().starts_with("rotation "));
}

#[test]
fn cpp_includes_the_header_and_gets_an_error_code() {
    let exe = std::env::temp_dir().join(format!("graspar_header_check_{}", std::process::id()));
    build("c++", "examples/c/header_check.cpp", &exe);
    let out = Command::new(&exe).output().unwrap();
    let _ = std::fs::remove_file(&exe);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("status 3"), "{text}");
    assert!(text.contains("at least 3 distinct points"), "{text}");
}
