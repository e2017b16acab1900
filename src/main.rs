//! The `linesail` program. Native: the command line, and the desktop app when no command is
//! given. Web: the app on the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
mod cli;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    cli::main()
}

#[cfg(all(target_arch = "wasm32", not(feature = "gui")))]
compile_error!("the web build is the app: build it with the `gui` feature (the default)");

#[cfg(all(target_arch = "wasm32", feature = "gui"))]
fn main() {
    linesail::app::web::start("linesail_canvas");
}
