//! The line-sail map: a case run over a grid of two inputs, one figure per cell, with the
//! line-sail boundary (the zero contour of overshoot minus threshold, MODEL.md section 7).

use super::{Axis, Figure, Item};
use crate::case::{real_at, with_overrides, Case};
use crate::error::CaseError;
use serde::{Deserialize, Serialize};

/// The figure a map shows unless told otherwise.
pub const DEFAULT_METRIC: &str = "max_overshoot_ft";

/// The field path of the pilot parachute's drag factor, which a map answers for.
pub const PILOT_FACTOR: &str = "pilot.cds_scale";

/// What a map runs and shows.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapSpec {
    /// The horizontal axis.
    pub x: Axis,
    /// The vertical axis.
    pub y: Axis,
    /// The figure's key (see [`super::FIGURES`]). Default [`DEFAULT_METRIC`].
    pub metric: String,
}

impl MapSpec {
    /// Number of cells.
    pub fn len(&self) -> usize {
        self.x.n * self.y.n
    }

    /// Whether the map has no cells (never, for a checked spec).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The metric's figure.
    pub fn figure(&self) -> Option<Figure> {
        Figure::by_key(&self.metric)
    }

    /// The grid indices (ix, iy) of cell `i`: x runs fastest.
    pub fn cell(&self, i: usize) -> (usize, usize) {
        (i % self.x.n, i / self.x.n)
    }

    /// The case of cell `i`: `case` with both axes' fields set.
    pub fn case(&self, case: &Case, i: usize) -> Result<Case, CaseError> {
        let (ix, iy) = self.cell(i);
        let x = format!("{}", self.x.value(ix));
        let y = format!("{}", self.y.value(iy));
        with_overrides(
            case,
            [
                (self.x.path.as_str(), x.as_str()),
                (self.y.path.as_str(), y.as_str()),
            ],
        )
    }

    /// Runs cell `i`.
    pub fn run_cell(&self, case: &Case, i: usize) -> Item {
        match self.case(case, i) {
            Ok(c) => Item::run(&c),
            Err(e) => Item::failed(e.to_string()),
        }
    }
}

/// The field path of the angle of attack.
pub const ANGLE_OF_ATTACK: &str = "flight.aoa_deg";

/// The app's coarse map of `case`: 9 angles of attack from 0 to 40 deg by 5, and 11 pilot
/// factors from 0.25 to 7.75 by 0.75 (the paper's two runs, 20 deg at 1 and at 4, on grid
/// points; the resolved F-111 stops sailing at 20 deg near 4.4, docs/guide/studies.md),
/// each range widened in whole steps to take in the case's own point (the pilot factor
/// upward only).
pub fn coarse(case: &Case) -> MapSpec {
    let widen = |lo: f64, hi: f64, n: usize, v: f64| {
        let step = (hi - lo) / (n - 1) as f64;
        let below = ((lo - v) / step).ceil().max(0.0) as usize;
        let above = ((v - hi) / step).ceil().max(0.0) as usize;
        (
            lo - below as f64 * step,
            hi + above as f64 * step,
            n + below + above,
        )
    };
    let (alo, ahi, an) = widen(0.0, 40.0, 9, case.flight.aoa_deg.clamp(-180.0, 180.0));
    // Upward only: below 0.25 the next step would be a negative drag area.
    let (plo, phi, pn) = widen(0.25, 7.75, 11, case.pilot.cds_scale.max(0.25));
    MapSpec {
        x: Axis {
            path: ANGLE_OF_ATTACK.into(),
            lo: alo,
            hi: ahi,
            n: an,
        },
        y: Axis {
            path: PILOT_FACTOR.into(),
            lo: plo,
            hi: phi,
            n: pn,
        },
        metric: DEFAULT_METRIC.into(),
    }
}

/// A finished map: the spec, the case it was run about, and one item per cell.
#[derive(Debug, Clone, PartialEq)]
pub struct Map {
    /// The grid and metric.
    pub spec: MapSpec,
    /// The case's own point (x, y): its values of the two fields.
    pub point: Option<[f64; 2]>,
    /// One item per cell, in cell order.
    pub items: Vec<Item>,
}

/// The sizing a map gives (see [`Map::sizing_answer`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapSizing {
    /// The governing value's answer over the other axis from its lowest value to
    /// `up_to`; `None` where every factor sails even at the lowest.
    pub answer: Option<PilotAnswer>,
    /// The last value of the other axis the answer covers.
    pub up_to: Option<f64>,
    /// The values of the other axis at which every pilot factor on the map sails.
    pub every_factor_sails: Vec<f64>,
}

/// One straight piece of a contour, from one point to another in axis units.
pub type Segment = [[f64; 2]; 2];

/// The smallest pilot factor without line sail at one value of the other axis.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PilotAnswer {
    /// The other axis's value.
    pub at: f64,
    /// The smallest grid value from which no larger one sails (`None`: even the largest
    /// sails).
    pub grid: Option<f64>,
    /// Where the overshoot crosses the threshold, linear between the last sailing and the
    /// first clear grid value (`None` where the grid gives no crossing).
    pub interpolated: Option<f64>,
}

impl Map {
    /// The map of `case` over `spec`, its items given.
    pub fn new(spec: MapSpec, case: &Case, items: Vec<Item>) -> Map {
        let point = real_at(case, &spec.x.path).zip(real_at(case, &spec.y.path));
        Map {
            point: point.map(|(x, y)| [x, y]),
            spec,
            items,
        }
    }

    /// The metric in cell (ix, iy).
    pub fn value(&self, ix: usize, iy: usize) -> Option<f64> {
        let i = iy * self.spec.x.n + ix;
        self.items.get(i)?.figure(&self.spec.metric)
    }

    /// The smallest and largest metric value of the map.
    pub fn range(&self) -> Option<(f64, f64)> {
        let vals = self
            .items
            .iter()
            .filter_map(|it| it.figure(&self.spec.metric));
        vals.fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((a, b)) => Some((f64::min(a, v), f64::max(b, v))),
        })
    }

    /// The line-sail boundary: the zero contour of [`Item::sail_excess_ft`] through the
    /// cell centres (marching squares, linear along each edge).
    pub fn boundary(&self) -> Vec<Segment> {
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let xs = self.spec.x.values();
        let ys = self.spec.y.values();
        let g = |ix: usize, iy: usize| self.items[iy * nx + ix].sail_excess_ft();
        let mut out = Vec::new();
        for iy in 0..ny.saturating_sub(1) {
            for ix in 0..nx.saturating_sub(1) {
                let corners = [(ix, iy), (ix + 1, iy), (ix + 1, iy + 1), (ix, iy + 1)];
                let Some(v) = corners
                    .iter()
                    .map(|&(i, j)| g(i, j))
                    .collect::<Option<Vec<f64>>>()
                else {
                    continue;
                };
                let p = |k: usize| [xs[corners[k].0], ys[corners[k].1]];
                // Where the contour crosses each edge k (corner k to k+1).
                let cross: Vec<Option<[f64; 2]>> = (0..4)
                    .map(|k| {
                        let (a, b) = (v[k], v[(k + 1) % 4]);
                        if (a > 0.0) == (b > 0.0) {
                            return None;
                        }
                        let t = a / (a - b);
                        let (pa, pb) = (p(k), p((k + 1) % 4));
                        Some([pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])])
                    })
                    .collect();
                let edges: Vec<usize> = (0..4).filter(|&k| cross[k].is_some()).collect();
                match edges.len() {
                    2 => out.push([cross[edges[0]].unwrap(), cross[edges[1]].unwrap()]),
                    4 => {
                        // A saddle: the centre's sign (the mean) decides which corners join.
                        let centre = v.iter().sum::<f64>() / 4.0;
                        let c = |k: usize| cross[k].unwrap();
                        if (centre > 0.0) == (v[0] > 0.0) {
                            out.push([c(0), c(1)]);
                            out.push([c(2), c(3)]);
                        } else {
                            out.push([c(3), c(0)]);
                            out.push([c(1), c(2)]);
                        }
                    }
                    _ => {}
                }
            }
        }
        out
    }

    /// Per value of the other axis, the smallest pilot factor without sail; `None` unless
    /// one axis is [`PILOT_FACTOR`].
    pub fn pilot_answers(&self) -> Option<Vec<PilotAnswer>> {
        let pilot_is_y = if self.spec.y.path == PILOT_FACTOR {
            true
        } else if self.spec.x.path == PILOT_FACTOR {
            false
        } else {
            return None;
        };
        let (pilot, other) = if pilot_is_y {
            (&self.spec.y, &self.spec.x)
        } else {
            (&self.spec.x, &self.spec.y)
        };
        let nx = self.spec.x.n;
        let item = |o: usize, p: usize| {
            let (ix, iy) = if pilot_is_y { (o, p) } else { (p, o) };
            &self.items[iy * nx + ix]
        };
        Some(
            (0..other.n)
                .map(|o| {
                    let sails = |p: usize| item(o, p).line_sail || item(o, p).error.is_some();
                    // The first value from which none sails.
                    let first = (0..pilot.n).rev().take_while(|&p| !sails(p)).last();
                    let grid = first.map(|p| pilot.value(p));
                    let interpolated = first.filter(|&p| p > 0).and_then(|p| {
                        let a = item(o, p - 1).sail_excess_ft()?;
                        let b = item(o, p).sail_excess_ft()?;
                        let (xa, xb) = (pilot.value(p - 1), pilot.value(p));
                        (a > 0.0 && b <= 0.0).then(|| xa + (xb - xa) * a / (a - b))
                    });
                    PilotAnswer {
                        at: other.value(o),
                        grid,
                        interpolated,
                    }
                })
                .collect(),
        )
    }

    /// The sizing answer the map gives for no line sail over its other axis, as `linesail
    /// size --require no_sail` gives it on the map's grid (docs/guide/sizing.md): the
    /// largest of the per-value smallest pilot factors (grid values) over the values from
    /// the lowest up to the first where every pilot factor sails, with the value it belongs
    /// to (the governing point), and the values where every factor sails. `None` where
    /// neither axis is the pilot factor.
    pub fn sizing_answer(&self) -> Option<MapSizing> {
        let answers = self.pilot_answers()?;
        let first_bad = answers
            .iter()
            .position(|a| a.grid.is_none())
            .unwrap_or(answers.len());
        // The first of equal values governs, as in a sizing.
        let answer = answers[..first_bad]
            .iter()
            .fold(None, |best: Option<PilotAnswer>, a| match best {
                Some(b) if b.grid >= a.grid => Some(b),
                _ => Some(*a),
            });
        Some(MapSizing {
            answer,
            up_to: first_bad.checked_sub(1).map(|i| answers[i].at),
            every_factor_sails: answers
                .iter()
                .filter(|a| a.grid.is_none())
                .map(|a| a.at)
                .collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn item(excess: f64) -> Item {
        let mut it = Item::failed("");
        it.error = None;
        it.threshold_ft = 1.0;
        it.line_sail = excess > 0.0;
        let k = super::super::FIGURES
            .iter()
            .position(|f| f.key == DEFAULT_METRIC)
            .unwrap();
        it.figures[k] = Some(1.0 + excess);
        it
    }

    fn spec(nx: usize, ny: usize) -> MapSpec {
        MapSpec {
            x: Axis {
                path: "flight.aoa_deg".into(),
                lo: 0.0,
                hi: (nx - 1) as f64,
                n: nx,
            },
            y: Axis {
                path: PILOT_FACTOR.into(),
                lo: 0.0,
                hi: (ny - 1) as f64,
                n: ny,
            },
            metric: DEFAULT_METRIC.into(),
        }
    }

    #[test]
    fn the_maps_sizing_is_the_worst_column_up_to_the_first_that_always_sails() {
        // 4 angles x 4 pilot factors (0 to 3): angle a sails below factor a, so angle 3 is
        // clear only at 3 and a fifth angle would never be; here angle 2 sails everywhere.
        let s = spec(4, 4);
        let sails = |ix: usize, iy: usize| match ix {
            2 => true,
            _ => iy < ix,
        };
        let items = (0..16)
            .map(|i| {
                let (ix, iy) = s.cell(i);
                item(if sails(ix, iy) { 1.0 } else { -1.0 })
            })
            .collect();
        let f111 = crate::case::builtin("f111").unwrap();
        let m = Map::new(s, &f111, items);
        let sized = m.sizing_answer().unwrap();
        // Angles 0 and 1 are covered (factors 0 and 1), angle 2 always sails, angle 3 (3)
        // lies beyond it.
        let a = sized.answer.unwrap();
        assert_eq!((a.at, a.grid), (1.0, Some(1.0)));
        assert_eq!(sized.up_to, Some(1.0));
        assert_eq!(sized.every_factor_sails, vec![2.0]);
    }

    #[test]
    fn the_coarse_map_takes_in_the_case() {
        let f111 = crate::case::builtin("f111").unwrap();
        let c = coarse(&f111);
        assert_eq!(
            (c.x.lo, c.x.hi, c.x.n, c.y.lo, c.y.hi, c.y.n),
            (0.0, 40.0, 9, 0.25, 7.75, 11)
        );
        assert_eq!((c.y.value(1), c.y.value(5)), (1.0, 4.0));
        assert_eq!(c.x.value(4), 20.0);
        let mut wide = f111.clone();
        wide.flight.aoa_deg = 45.0;
        wide.pilot.cds_scale = 9.0;
        let c = coarse(&wide);
        assert_eq!((c.x.hi, c.x.n), (45.0, 10));
        assert_eq!((c.y.hi, c.y.n), (9.25, 13));
        wide.flight.aoa_deg = -3.0;
        let c = coarse(&wide);
        assert_eq!((c.x.lo, c.x.hi, c.x.n), (-5.0, 40.0, 10));
    }

    #[test]
    fn the_boundary_of_a_plane_is_its_zero_line() {
        // excess = x - 1.4 - 0.5 y: the zero line runs from (1.4, 0) to (2.4, 2).
        let s = spec(4, 3);
        let items = (0..12)
            .map(|i| {
                let (x, y) = s.cell(i);
                item(x as f64 - 1.4 - 0.5 * y as f64)
            })
            .collect();
        let m = Map {
            spec: s,
            point: None,
            items,
        };
        let segs = m.boundary();
        let mut length = 0.0;
        for seg in &segs {
            for p in seg {
                assert!((p[0] - 1.4 - 0.5 * p[1]).abs() < 1e-12, "{p:?}");
            }
            length += f64::hypot(seg[1][0] - seg[0][0], seg[1][1] - seg[0][1]);
        }
        assert!((length - 5f64.sqrt()).abs() < 1e-12, "{length}");
    }

    #[test]
    fn the_pilot_answer_is_where_no_larger_factor_sails() {
        // Sail while y < 1.25 + x / 2 (x along aoa, y the factor 0..4).
        let s = spec(3, 5);
        let items = (0..15)
            .map(|i| {
                let (x, y) = s.cell(i);
                item(1.25 + 0.5 * x as f64 - y as f64)
            })
            .collect();
        let m = Map {
            spec: s,
            point: None,
            items,
        };
        let a = m.pilot_answers().unwrap();
        assert_eq!(a.len(), 3);
        assert_eq!(a[0].grid, Some(2.0));
        assert!((a[0].interpolated.unwrap() - 1.25).abs() < 1e-12);
        assert_eq!(a[2].grid, Some(3.0));
        assert!((a[2].interpolated.unwrap() - 2.25).abs() < 1e-12);
    }
}
