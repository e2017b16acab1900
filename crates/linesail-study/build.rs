//! Records the source revision the crate is built from (`LINESAIL_REVISION`), which a
//! report's provenance names; nothing where the source is not a git checkout.

use std::path::Path;
use std::process::Command;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let git = root.join(".git");
    // Rebuilt when the checkout moves to another commit.
    println!("cargo:rerun-if-changed={}", git.join("HEAD").display());
    if let Ok(head) = std::fs::read_to_string(git.join("HEAD")) {
        if let Some(r) = head.strip_prefix("ref: ") {
            println!("cargo:rerun-if-changed={}", git.join(r.trim()).display());
        }
    }
    println!(
        "cargo:rerun-if-changed={}",
        git.join("packed-refs").display()
    );
    let out = Command::new("git")
        .args(["rev-parse", "HEAD"])
        .current_dir(&root)
        .output();
    if let Ok(o) = out {
        let rev = String::from_utf8_lossy(&o.stdout).trim().to_string();
        if o.status.success() && rev.len() == 40 {
            println!("cargo:rustc-env=LINESAIL_REVISION={rev}");
        }
    }
}
