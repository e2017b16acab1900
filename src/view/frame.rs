//! The forebody frame on screen: which rectangle of the x-y plane (ft) is shown, and how a
//! point in it maps to a pixel. Equal scale on both axes, y up.

use eframe::egui::{pos2, Pos2, Rect};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// The margin of a fitted box: a fraction of its larger side on each side.
pub const FIT_MARGIN: f64 = 0.06;

/// A rectangle of the forebody frame, ft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ViewBox {
    /// Lower-left corner (smallest x and y), ft.
    pub min: DVec2,
    /// Upper-right corner, ft.
    pub max: DVec2,
}

impl ViewBox {
    /// The box from two corners in any order.
    pub fn new(a: DVec2, b: DVec2) -> Self {
        Self {
            min: a.min(b),
            max: a.max(b),
        }
    }

    /// The smallest box holding every point, grown by `margin` (a fraction of its larger
    /// side) on each side, and at least 1 ft across.
    pub fn fit(points: impl IntoIterator<Item = DVec2>, margin: f64) -> Option<Self> {
        let mut it = points.into_iter();
        let first = it.next()?;
        let (mut lo, mut hi) = (first, first);
        for p in it {
            lo = lo.min(p);
            hi = hi.max(p);
        }
        let pad = (hi - lo).max_element().max(1.0) * margin;
        Some(Self {
            min: lo - DVec2::splat(pad),
            max: hi + DVec2::splat(pad),
        })
    }

    /// Width and height, ft.
    pub fn size(&self) -> DVec2 {
        self.max - self.min
    }

    /// Centre, ft.
    pub fn center(&self) -> DVec2 {
        0.5 * (self.min + self.max)
    }

    /// Parses `XMIN,YMIN,XMAX,YMAX` (ft).
    pub fn parse(s: &str) -> Result<Self, String> {
        let v: Result<Vec<f64>, _> = s.split(',').map(|x| x.trim().parse::<f64>()).collect();
        match v.as_deref() {
            Ok([x0, y0, x1, y1]) if [x0, y0, x1, y1].iter().all(|x| x.is_finite()) => {
                if x1 <= x0 || y1 <= y0 {
                    Err(format!("`{s}`: need XMIN < XMAX and YMIN < YMAX"))
                } else {
                    Ok(Self::new(DVec2::new(*x0, *y0), DVec2::new(*x1, *y1)))
                }
            }
            _ => Err(format!("`{s}` is not XMIN,YMIN,XMAX,YMAX in ft")),
        }
    }
}

/// Maps the forebody frame onto a screen rectangle (egui points, y down). The view box is
/// centred in the rectangle at the largest equal scale that shows all of it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mapping {
    /// The screen rectangle, points.
    pub rect: Rect,
    /// The frame point at the rectangle's centre, ft.
    pub center: DVec2,
    /// Points per ft.
    pub scale: f64,
}

impl Mapping {
    /// The mapping that shows `view` in `rect`.
    pub fn new(view: ViewBox, rect: Rect) -> Self {
        let size = view.size().max(DVec2::splat(1e-9));
        let scale = (f64::from(rect.width()) / size.x).min(f64::from(rect.height()) / size.y);
        Self {
            rect,
            center: view.center(),
            scale,
        }
    }

    /// Screen position of a frame point.
    pub fn to_screen(&self, p: DVec2) -> Pos2 {
        let c = self.rect.center();
        let d = (p - self.center) * self.scale;
        pos2(c.x + d.x as f32, c.y - d.y as f32)
    }

    /// Frame point under a screen position.
    pub fn to_frame(&self, s: Pos2) -> DVec2 {
        let c = self.rect.center();
        DVec2::new(
            f64::from(s.x - c.x) / self.scale,
            f64::from(c.y - s.y) / self.scale,
        ) + self.center
    }

    /// The frame rectangle actually visible (the view box grown to the screen's aspect).
    pub fn visible(&self) -> ViewBox {
        ViewBox::new(
            self.to_frame(self.rect.left_bottom()),
            self.to_frame(self.rect.right_top()),
        )
    }

    /// The same mapping zoomed by `factor` (> 1 in) about the frame point `at`.
    pub fn zoomed(&self, factor: f64, at: DVec2) -> Self {
        Self {
            rect: self.rect,
            center: at + (self.center - at) / factor,
            scale: self.scale * factor,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_point_lands_on_the_expected_pixel() {
        // 100 x 50 ft shown in an 800 x 400 rectangle at (10, 20): 8 points per ft.
        let view = ViewBox::new(DVec2::new(-90.0, -25.0), DVec2::new(10.0, 25.0));
        let m = Mapping::new(
            view,
            Rect::from_min_size(pos2(10.0, 20.0), [800.0, 400.0].into()),
        );
        assert_eq!(m.scale, 8.0);
        assert_eq!(m.to_screen(DVec2::new(-40.0, 0.0)), pos2(410.0, 220.0));
        // The forebody (origin) lies 10 ft from the right edge; y up is screen up.
        assert_eq!(m.to_screen(DVec2::ZERO), pos2(730.0, 220.0));
        assert_eq!(m.to_screen(DVec2::new(0.0, 25.0)), pos2(730.0, 20.0));
        assert_eq!(m.to_frame(pos2(730.0, 20.0)), DVec2::new(0.0, 25.0));
    }

    #[test]
    fn equal_scale_centres_the_narrow_axis() {
        let view = ViewBox::new(DVec2::new(0.0, 0.0), DVec2::new(10.0, 10.0));
        let m = Mapping::new(
            view,
            Rect::from_min_size(pos2(0.0, 0.0), [200.0, 100.0].into()),
        );
        assert_eq!(m.scale, 10.0);
        assert_eq!(m.to_screen(DVec2::new(0.0, 0.0)), pos2(50.0, 100.0));
        let vis = m.visible();
        assert_eq!((vis.min.x, vis.max.x), (-5.0, 15.0));
    }

    #[test]
    fn fit_and_parse() {
        let b = ViewBox::fit([DVec2::new(0.0, 0.0), DVec2::new(-10.0, 2.0)], 0.1).unwrap();
        assert_eq!(b.min, DVec2::new(-11.0, -1.0));
        assert_eq!(b.max, DVec2::new(1.0, 3.0));
        assert_eq!(
            ViewBox::parse("-80,-20,10,15").unwrap(),
            ViewBox::new(DVec2::new(-80.0, -20.0), DVec2::new(10.0, 15.0))
        );
        assert!(ViewBox::parse("1,2,3").is_err());
        assert!(ViewBox::parse("5,0,1,1").is_err());
    }

    #[test]
    fn zoom_keeps_the_point_under_the_cursor() {
        let view = ViewBox::new(DVec2::new(0.0, 0.0), DVec2::new(10.0, 10.0));
        let m = Mapping::new(
            view,
            Rect::from_min_size(pos2(0.0, 0.0), [100.0, 100.0].into()),
        );
        let at = DVec2::new(2.0, 3.0);
        let z = m.zoomed(2.0, at);
        assert_eq!(z.to_screen(at), m.to_screen(at));
        assert_eq!(z.scale, 20.0);
    }
}
