//! The window's layout: the controls, the deployment view, the plots and the Map are tiles
//! (egui_tiles) the user resizes, drags by their tabs into another place, closes and opens
//! again from the View menu. The layout persists with the settings; "Reset layout" brings
//! back the default: the controls on the left, the view largest, the plots on its right
//! (docs/guide/app.md, "Layout").

use eframe::egui::{self, Ui};
use egui_tiles::{Container, Linear, LinearDir, Tile, TileId, Tiles, Tree};
use serde::{Deserialize, Serialize};

/// A tile's content.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Pane {
    /// The sliders, the summary and the field editor.
    Controls,
    /// The measured data and its comparison with the run (opened when data is).
    Data,
    /// The deployment view with its framing row.
    View,
    /// The time histories and the tension along the chain.
    Plots,
    /// The line-sail map.
    Map,
}

impl Pane {
    /// Every pane, in the View menu's order.
    pub const ALL: [Pane; 5] = [
        Pane::Controls,
        Pane::Data,
        Pane::View,
        Pane::Plots,
        Pane::Map,
    ];

    /// Its tab's title (and its View menu entry).
    pub fn title(self) -> &'static str {
        match self {
            Pane::Controls => "Case and summary",
            Pane::Data => "Measured data",
            Pane::View => "Deployment",
            Pane::Plots => "Time plots",
            Pane::Map => "Line-sail map",
        }
    }

    /// Its share of the default layout's width (the Map's when it is opened), or of the
    /// left column's height (the controls and the data).
    fn share(self) -> f32 {
        match self {
            Pane::Controls => 0.6,
            Pane::Data => 0.4,
            Pane::View => 0.42,
            Pane::Plots => 0.26,
            Pane::Map => 0.27,
        }
    }
}

/// The id of the layout's tree (its tiles' memory).
pub fn tree_id() -> egui::Id {
    egui::Id::unique("linesail layout")
}

/// The default layout, each pane under a tab: a left column of the controls over the
/// measured data (hidden until data is opened), then the view, the plots and the Map
/// (hidden until opened) side by side.
pub fn default_tree() -> Tree<Pane> {
    let mut tiles = Tiles::default();
    let tab = |tiles: &mut Tiles<Pane>, pane: Pane| {
        let id = tiles.insert_pane(pane);
        tiles.insert_tab_tile(vec![id])
    };
    let mut column = Linear::new(LinearDir::Vertical, Vec::new());
    for pane in [Pane::Controls, Pane::Data] {
        let t = tab(&mut tiles, pane);
        column.children.push(t);
        column.shares.set_share(t, pane.share());
    }
    let column = tiles.insert_new(Tile::Container(Container::Linear(column)));
    let mut row = Linear::new(LinearDir::Horizontal, vec![column]);
    // Wide enough for the summary's five columns at 1280 wide.
    row.shares.set_share(column, 0.32);
    for pane in [Pane::View, Pane::Plots, Pane::Map] {
        let t = tab(&mut tiles, pane);
        row.children.push(t);
        row.shares.set_share(t, pane.share());
    }
    let root = tiles.insert_new(Tile::Container(Container::Linear(row)));
    let mut tree = Tree::new(tree_id(), root, tiles);
    set_open(&mut tree, Pane::Data, false);
    set_open(&mut tree, Pane::Map, false);
    tree
}

/// Whether `tree` holds every pane once (a stored layout from another version may not).
pub fn is_whole(tree: &Tree<Pane>) -> bool {
    Pane::ALL.iter().all(|p| {
        tree.tiles
            .iter()
            .filter(|(_, t)| matches!(t, Tile::Pane(q) if q == p))
            .count()
            == 1
    })
}

/// The tile holding `pane`.
pub fn tile_of(tree: &Tree<Pane>, pane: Pane) -> Option<TileId> {
    tree.tiles.find_pane(&pane)
}

/// Whether `pane` is shown.
pub fn is_open(tree: &Tree<Pane>, pane: Pane) -> bool {
    tile_of(tree, pane).is_some_and(|id| tree.tiles.is_visible(id))
}

/// Shows or hides `pane`, and the tab container around it when it is that container's only
/// child (so that no empty tab bar is left).
pub fn set_open(tree: &mut Tree<Pane>, pane: Pane, open: bool) {
    let Some(id) = tile_of(tree, pane) else {
        return;
    };
    tree.tiles.set_visible(id, open);
    if let Some(parent) = tree.tiles.parent_of(id) {
        if let Some(Tile::Container(Container::Tabs(tabs))) = tree.tiles.get(parent) {
            if tabs.children.len() == 1 {
                tree.tiles.set_visible(parent, open);
            }
        }
    }
}

/// The View menu: a switch for each pane and "Reset layout". Returns the panes switched
/// (pane, open) and whether the layout is to be reset.
pub fn view_menu(ui: &mut Ui, tree: &Tree<Pane>) -> (Vec<(Pane, bool)>, bool) {
    let mut switched = Vec::new();
    let mut reset = false;
    ui.menu_button("View", |ui| {
        for pane in Pane::ALL {
            let mut open = is_open(tree, pane);
            if ui.checkbox(&mut open, pane.title()).changed() {
                switched.push((pane, open));
            }
        }
        ui.separator();
        if ui
            .button("Reset layout")
            .on_hover_text("The controls on the left, the view largest, the plots on its right")
            .clicked()
        {
            reset = true;
            ui.close();
        }
    });
    (switched, reset)
}
