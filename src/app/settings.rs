//! What the app remembers between sessions.

use super::time_control::TimeControl;
use serde::{Deserialize, Serialize};

/// Persisted UI state: panels, playback, the last case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Playback speed and loop (time itself is not kept).
    pub time: TimeControl,
    /// Overlay instants every `overlay_every_s` (the paper's Fig. 11).
    pub overlay: bool,
    /// Spacing of the overlaid instants, s. Default 0.05.
    pub overlay_every_s: f64,
    /// The "all fields" editor is open.
    pub show_editor: bool,
    /// The riser-tension plot shows the filtered reading (when the case has a filter).
    pub riser_filtered: bool,
    /// The last case, as RON, and where it came from.
    pub last_case_ron: Option<String>,
    /// Name of the last case's source (built-in name or file path).
    pub last_case_source: Option<String>,
    /// Case and data files opened, newest first (at most [`RECENT_FILES`]).
    pub recent_files: Vec<String>,
    /// The panes' layout, and with it which panes are shown (`None`: the default,
    /// [`super::layout::default_tree`]). The tree is the only record of what is shown.
    pub layout: Option<egui_tiles::Tree<super::layout::Pane>>,
}

/// How many recent files the menu keeps.
pub const RECENT_FILES: usize = 8;

impl Settings {
    /// Puts `path` first among the recent files (once), dropping the oldest past the limit.
    pub fn remember(&mut self, path: &str) {
        self.recent_files.retain(|p| p != path);
        self.recent_files.insert(0, path.to_string());
        self.recent_files.truncate(RECENT_FILES);
    }
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            time: TimeControl::default(),
            overlay: false,
            overlay_every_s: 0.05,
            show_editor: false,
            riser_filtered: false,
            last_case_ron: None,
            last_case_source: None,
            recent_files: Vec::new(),
            layout: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_remembered_file_goes_first_once_and_the_oldest_drop_off() {
        let mut s = Settings::default();
        for i in 0..10 {
            s.remember(&format!("f{i}.ron"));
        }
        assert_eq!(s.recent_files.len(), RECENT_FILES);
        assert_eq!(s.recent_files[0], "f9.ron");
        assert_eq!(s.recent_files[RECENT_FILES - 1], "f2.ron");
        s.remember("f5.ron");
        assert_eq!(s.recent_files[0], "f5.ron");
        assert_eq!(s.recent_files.iter().filter(|p| *p == "f5.ron").count(), 1);
        assert_eq!(s.recent_files.len(), RECENT_FILES);
    }
}
