//! The Map panel: a coarse line-sail map of the current case over angle of attack and
//! pilot factor, filled in cell by cell in the background after the live run, drawn with the
//! same chart as `linesail map --png`; a click on a cell loads that cell's case. A map
//! depends on the case but for its two mapped fields, so moving either keeps it; any other
//! change starts a new one.

use super::runner::MapRequest;
use super::Action;
use crate::case::Case;
use crate::charts;
use crate::study::map::{self, Map, MapSpec};
use crate::study::Item;
use eframe::egui::{self, Ui};

/// The id of the app's map chart (see [`charts::map::plot_id`]).
pub const MAP_ID: &str = "app";

/// What the panel holds.
#[derive(Debug, Clone, Default)]
pub struct MapPanel {
    /// The case the map is of, with the two mapped fields at fixed values.
    key: Option<Case>,
    /// The grid.
    spec: Option<MapSpec>,
    /// Each cell's run, as it arrives.
    items: Vec<Option<Item>>,
    /// The run generation whose job computes the missing cells.
    asked: Option<u64>,
}

/// The case with its mapped fields at fixed values: two cases with the same key have the
/// same map.
fn key(case: &Case) -> Case {
    let mut k = case.clone();
    k.flight.aoa_deg = 0.0;
    k.pilot.cds_scale = 1.0;
    k
}

impl MapPanel {
    /// The cells to ask run `generation` for, if any: a new map when `case` changed in
    /// anything but the mapped fields, else the cells still missing when no job of this
    /// generation has them.
    pub fn want(&mut self, generation: u64, case: &Case) -> Option<MapRequest> {
        let k = key(case);
        let spec = map::coarse(case);
        if self.key.as_ref() != Some(&k) || self.spec.as_ref() != Some(&spec) {
            self.items = vec![None; spec.len()];
            self.key = Some(k);
            self.spec = Some(spec);
            self.asked = None;
        }
        let cells: Vec<usize> = (0..self.items.len())
            .filter(|&i| self.items[i].is_none())
            .collect();
        if cells.is_empty() || self.asked == Some(generation) {
            return None;
        }
        self.asked = Some(generation);
        Some(MapRequest {
            spec: self.spec.clone().expect("set above"),
            cells,
        })
    }

    /// Takes in a cell of run `generation`; cells of older jobs are dropped.
    pub fn absorb(&mut self, generation: u64, index: usize, item: Item) {
        if self.asked == Some(generation) {
            if let Some(slot) = self.items.get_mut(index) {
                *slot = Some(item);
            }
        }
    }

    /// Cells in, of all.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.items.iter().filter(|i| i.is_some()).count(),
            self.items.len(),
        )
    }

    /// Whether cells are still to come.
    pub fn pending(&self) -> bool {
        self.items.iter().any(|i| i.is_none())
    }

    /// The grid.
    pub fn spec(&self) -> Option<&MapSpec> {
        self.spec.as_ref()
    }

    /// The map as it stands, `case`'s point marked; cells still to come are blank.
    pub fn map(&self, case: &Case) -> Option<Map> {
        let spec = self.spec.clone()?;
        let items = self
            .items
            .iter()
            .map(|i| i.clone().unwrap_or_else(|| Item::failed("not yet run")))
            .collect();
        Some(Map::new(spec, case, items))
    }

    /// Draws the panel for `case`: the map as it stands, the smallest pilot factor without
    /// sail at the case's angle, and the chart. A click on a cell asks the app to run that
    /// cell's case.
    pub fn show(&self, ui: &mut Ui, case: &Case) -> Option<Action> {
        ui.heading("Line-sail map");
        let (done, all) = self.progress();
        if done < all {
            ui.label(format!("computing: {done} of {all} runs"));
        } else {
            ui.label(format!("{all} runs of this case. Click a cell to load it."));
        }
        let map = self.map(case)?;
        if let Some(answers) = map.pilot_answers() {
            // The column nearest the case's angle of attack.
            let aoa = case.flight.aoa_deg;
            if let Some(a) = answers
                .iter()
                .min_by(|a, b| (a.at - aoa).abs().total_cmp(&(b.at - aoa).abs()))
            {
                let text = match (a.grid, a.interpolated) {
                    _ if done < all => String::new(),
                    (None, _) => format!(
                        "At {:.0} deg every pilot factor on the map sails.",
                        a.at
                    ),
                    (Some(g), Some(b)) => format!(
                        "At {:.0} deg: no line sail from pilot factor {g:.2} on the grid (the boundary at {b:.2}).",
                        a.at
                    ),
                    (Some(g), None) => format!("At {:.0} deg: no line sail from pilot factor {g:.2}.", a.at),
                };
                if !text.is_empty() {
                    ui.label(text);
                }
            }
        }
        // The sizing answer over the map's angles, its governing point ringed on the chart.
        let mut marks = Vec::new();
        if let Some(sizing) = map.sizing_answer().filter(|_| done == all) {
            ui.label(sizing_text(map.spec.x.lo, &sizing));
            if let Some(a) = sizing.answer {
                let g = a.grid.expect("a sizing answer has a grid value");
                // No label: in the panel a legend would cover the cells, and the ring is
                // named in the line above and the chart's title.
                marks.push(charts::map::Mark {
                    label: String::new(),
                    at: [a.at, g],
                });
            }
        }
        let height = (ui.available_width() * 1.1).min(ui.available_height());
        let mut clicked = None;
        ui.allocate_ui(egui::vec2(ui.available_width(), height), |ui| {
            clicked = charts::map::show(
                ui,
                MAP_ID,
                "max overshoot (ft); white: the line-sail boundary; red: this case; orange ring: the sizing's governing point",
                &map,
                &marks,
            );
        });
        clicked
            .and_then(|i| map.spec.case(case, i).ok())
            .map(|c| Action::SetCase(Box::new(c)))
    }
}

/// What the panel says of the map's sizing, its angles starting at `lo` deg.
pub fn sizing_text(lo: f64, s: &map::MapSizing) -> String {
    let sails = s
        .every_factor_sails
        .iter()
        .map(|a| format!("{a:.0}"))
        .collect::<Vec<_>>()
        .join(", ");
    match (&s.answer, s.up_to) {
        (Some(a), Some(up_to)) => {
            let g = a.grid.expect("a sizing answer has a grid value");
            let beyond = if sails.is_empty() {
                String::new()
            } else {
                format!("; at {sails} deg every pilot factor on the map sails")
            };
            format!(
                "Sizing for no line sail over {lo:.0} to {up_to:.0} deg: pilot factor {g:.2}, governed by {:.0} deg{beyond} (linesail size for a finer answer).",
                a.at
            )
        }
        _ => format!(
            "Sizing for no line sail: none on the map (at {sails} deg every pilot factor sails)."
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moving_a_mapped_field_keeps_the_map_and_anything_else_renews_it() {
        let f111 = crate::case::builtin("f111").unwrap();
        let mut p = MapPanel::default();
        let req = p.want(1, &f111).unwrap();
        assert_eq!(req.cells.len(), 99);
        assert!(p.want(1, &f111).is_none(), "asked once per generation");
        for i in 0..50 {
            p.absorb(1, i, Item::failed("x"));
        }
        p.absorb(0, 60, Item::failed("stale"));
        assert_eq!(p.progress(), (50, 99));
        // A new angle: the same map, only the 49 missing cells asked again.
        let mut moved = f111.clone();
        moved.flight.aoa_deg = 8.0;
        moved.pilot.cds_scale = 3.25;
        let req = p.want(2, &moved).unwrap();
        assert_eq!(req.cells, (50..99).collect::<Vec<_>>());
        p.absorb(1, 70, Item::failed("from the cancelled job"));
        assert_eq!(p.progress(), (50, 99));
        // Another Mach: a new map.
        let mut other = moved.clone();
        other.flight.mach = 1.5;
        let req = p.want(3, &other).unwrap();
        assert_eq!(req.cells.len(), 99);
        assert_eq!(p.progress(), (0, 99));
    }
}
