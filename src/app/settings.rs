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
    /// The plots panel is open.
    pub show_plots: bool,
    /// The Map panel is open (its map is computed while it is).
    pub show_map: bool,
    /// The "all fields" editor is open.
    pub show_editor: bool,
    /// The riser-tension plot shows the filtered reading (when the case has a filter).
    pub riser_filtered: bool,
    /// The last case, as RON, and where it came from.
    pub last_case_ron: Option<String>,
    /// Name of the last case's source (built-in name or file path).
    pub last_case_source: Option<String>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            time: TimeControl::default(),
            overlay: false,
            overlay_every_s: 0.05,
            show_plots: true,
            show_map: false,
            show_editor: false,
            riser_filtered: false,
            last_case_ron: None,
            last_case_source: None,
        }
    }
}
