//! The desktop's file dialogs: the system's own (rfd: the XDG desktop portal, or zenity)
//! where the desktop offers one, else a file browser inside the window (egui_file). A
//! system dialog that gives up at once (no portal answered, no zenity) counts as none, and
//! the window's own browser opens in its place for the rest of the session.

use super::dialogs::FileAction;
use eframe::egui;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver};
use web_time::{Duration, Instant};

/// A system dialog that answers "nothing chosen" sooner than this never showed: nobody
/// cancels a dialog this fast.
pub const GAVE_UP_WITHIN: Duration = Duration::from_millis(300);

/// Which dialogs the app uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    /// The desktop's dialog, through rfd.
    System,
    /// egui_file's browser, inside the window.
    InApp,
}

impl Backend {
    /// The system's dialog when the desktop can offer one (a session bus, where the XDG
    /// portal lives, or zenity on the PATH), else the in-app browser.
    /// `LINESAIL_FILE_DIALOG=system` or `=app` decides instead.
    pub fn detect() -> Self {
        let bus = std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some();
        let zenity = std::env::var_os("PATH")
            .is_some_and(|p| std::env::split_paths(&p).any(|d| d.join("zenity").is_file()));
        Self::choose(
            std::env::var("LINESAIL_FILE_DIALOG").ok().as_deref(),
            bus,
            zenity,
        )
    }

    /// The choice [`Backend::detect`] makes from the override, whether there is a session
    /// bus, and whether zenity is on the PATH.
    pub fn choose(setting: Option<&str>, bus: bool, zenity: bool) -> Self {
        match setting {
            Some("system") => Backend::System,
            Some("app") => Backend::InApp,
            _ if bus || zenity => Backend::System,
            _ => Backend::InApp,
        }
    }
}

/// What a system dialog's answer means.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Answer {
    /// A file was chosen.
    Chosen(PathBuf),
    /// The person cancelled.
    Cancelled,
    /// It gave up at once: the desktop has no dialog to offer.
    NoDialog,
}

impl Answer {
    /// Reads the dialog's result, `elapsed` after it was opened.
    pub fn read(got: Option<PathBuf>, elapsed: Duration) -> Self {
        match got {
            Some(p) => Answer::Chosen(p),
            None if elapsed < GAVE_UP_WITHIN => Answer::NoDialog,
            None => Answer::Cancelled,
        }
    }
}

enum Pending {
    System {
        action: FileAction,
        chosen: Receiver<Option<PathBuf>>,
        since: Instant,
    },
    InApp {
        action: FileAction,
        dialog: Box<egui_file::FileDialog>,
    },
}

/// The open dialog, if any, and the backend in use.
pub struct Picker {
    /// The backend the next dialog uses.
    pub backend: Backend,
    pending: Option<Pending>,
    note: Option<String>,
}

impl Picker {
    /// No dialog open, on `backend`.
    pub fn new(backend: Backend) -> Self {
        Self {
            backend,
            pending: None,
            note: None,
        }
    }

    /// Whether a dialog is open.
    pub fn is_open(&self) -> bool {
        self.pending.is_some()
    }

    /// A message for the status line (the system dialog fell back).
    pub fn take_note(&mut self) -> Option<String> {
        self.note.take()
    }

    /// Opens the dialog for `action`, starting in `dir` (the working folder if `None`).
    pub fn begin(&mut self, action: FileAction, dir: Option<&Path>, ctx: &egui::Context) {
        let dir = dir
            .map(Path::to_path_buf)
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_default();
        let default_name = Path::new(action.default_path())
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let (kind, ext) = action.filter();
        self.pending = Some(match self.backend {
            Backend::System => {
                let (send, chosen) = channel();
                let wake = ctx.clone();
                let mut d = rfd::FileDialog::new()
                    .set_title(action.title())
                    .add_filter(kind, &[ext])
                    .set_directory(&dir);
                if !action.opens() {
                    d = d.set_file_name(&default_name);
                }
                let spawned = std::thread::Builder::new()
                    .name("linesail-file-dialog".into())
                    .spawn(move || {
                        let got = if action.opens() {
                            d.pick_file()
                        } else {
                            d.save_file()
                        };
                        let _ = send.send(got);
                        wake.request_repaint();
                    });
                if spawned.is_err() {
                    self.backend = Backend::InApp;
                    return self.begin(action, Some(&dir), ctx);
                }
                Pending::System {
                    action,
                    chosen,
                    since: Instant::now(),
                }
            }
            Backend::InApp => {
                let ext = ext.to_string();
                let filter = Box::new(move |p: &Path| {
                    p.is_dir()
                        || p.extension()
                            .is_some_and(|e| e.eq_ignore_ascii_case(ext.as_str()))
                });
                let mut dialog = if action.opens() {
                    egui_file::FileDialog::open_file()
                } else {
                    egui_file::FileDialog::save_file().default_filename(default_name)
                }
                .initial_path(dir)
                .title(action.title())
                .show_files_filter(filter)
                .show_rename(false)
                .show_new_folder(false);
                dialog.open();
                Pending::InApp {
                    action,
                    dialog: Box::new(dialog),
                }
            }
        });
    }

    /// Shows the in-app dialog or checks on the system one; the path chosen, once it is.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<(FileAction, PathBuf)> {
        match self.pending.as_mut()? {
            Pending::System {
                action,
                chosen,
                since,
            } => {
                let action = *action;
                let waited = since.elapsed();
                match chosen.try_recv() {
                    Ok(got) => {
                        self.pending = None;
                        match Answer::read(got, waited) {
                            Answer::Chosen(path) => Some((action, path)),
                            Answer::Cancelled => None,
                            Answer::NoDialog => {
                                self.backend = Backend::InApp;
                                self.note = Some(
                                    "the desktop offered no file dialog (no XDG portal answered, no zenity); using linesail's own"
                                        .into(),
                                );
                                self.begin(action, None, ctx);
                                None
                            }
                        }
                    }
                    Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                        self.pending = None;
                        None
                    }
                    Err(std::sync::mpsc::TryRecvError::Empty) => None,
                }
            }
            Pending::InApp { action, dialog } => {
                let action = *action;
                dialog.show(ctx);
                match dialog.state() {
                    egui_file::State::Selected => {
                        let path = dialog.path().map(Path::to_path_buf);
                        self.pending = None;
                        path.map(|p| (action, p))
                    }
                    egui_file::State::Open => None,
                    _ => {
                        self.pending = None;
                        None
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_system_dialog_is_chosen_where_the_desktop_has_one_unless_overridden() {
        assert_eq!(Backend::choose(None, true, false), Backend::System);
        assert_eq!(Backend::choose(None, false, true), Backend::System);
        assert_eq!(Backend::choose(None, false, false), Backend::InApp);
        assert_eq!(Backend::choose(Some("app"), true, true), Backend::InApp);
        assert_eq!(
            Backend::choose(Some("system"), false, false),
            Backend::System
        );
        assert_eq!(Backend::choose(Some("other"), false, false), Backend::InApp);
    }

    #[test]
    fn a_dialog_that_answers_nothing_at_once_is_no_dialog_and_later_a_cancel() {
        let p = PathBuf::from("d.csv");
        assert_eq!(
            Answer::read(Some(p.clone()), Duration::from_millis(1)),
            Answer::Chosen(p)
        );
        assert_eq!(
            Answer::read(None, Duration::from_millis(40)),
            Answer::NoDialog
        );
        assert_eq!(
            Answer::read(None, GAVE_UP_WITHIN + Duration::from_millis(1)),
            Answer::Cancelled
        );
    }
}
