//! Exports: the sampled time history as CSV, and pictures as PNG (their encoding and the
//! size option), for the command line and the app alike.

use crate::sim::{Outcome, Sample, Timeline};
use std::io::{self, Write};

/// The image as PNG bytes.
pub fn encode_png(img: &image::RgbaImage) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encoding PNG into memory cannot fail");
    out.into_inner()
}

/// Smallest and largest image side, px.
pub const SIZE_RANGE: (u32, u32) = (64, 8192);

/// Parses `WIDTHxHEIGHT` in pixels.
pub fn parse_size(s: &str) -> Result<[u32; 2], String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}` is not WIDTHxHEIGHT (for example 1920x1080)"))?;
    let side = |v: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: `{v}` is not a whole number of pixels"))?;
        if (SIZE_RANGE.0..=SIZE_RANGE.1).contains(&n) {
            Ok(n)
        } else {
            Err(format!(
                "`{s}`: each side must be {} to {} px",
                SIZE_RANGE.0, SIZE_RANGE.1
            ))
        }
    };
    Ok([side(w)?, side(h)?])
}

/// One column of the sampled time history, named as the CSV names it.
#[derive(Debug, Clone)]
pub struct Column {
    /// The CSV header, with its unit (`t_s`, `n3_x_ft`).
    pub name: String,
    kind: ColumnKind,
}

#[derive(Debug, Clone, Copy)]
enum ColumnKind {
    Scalar(fn(&Sample) -> Option<f64>),
    NodeX(usize),
    NodeY(usize),
}

impl Column {
    fn scalar(name: &str, get: fn(&Sample) -> Option<f64>) -> Self {
        Column {
            name: name.to_string(),
            kind: ColumnKind::Scalar(get),
        }
    }

    /// The column's value in one sample (`None`: blank in the CSV, not yet defined).
    pub fn value(&self, s: &Sample) -> Option<f64> {
        match self.kind {
            ColumnKind::Scalar(get) => get(s),
            ColumnKind::NodeX(j) => s.nodes.get(j).map(|p| p.x),
            ColumnKind::NodeY(j) => s.nodes.get(j).map(|p| p.y),
        }
    }
}

/// The history's columns: time, separation, riser tension (raw, and through the case's
/// telemetry filter: blank when it has none), sail measures, the lines' shape (tortuosity,
/// zigzag, slack fraction), deployed count, forebody, bag and every chain node's position
/// (blank until deployed), ft. The CSV and the Python package's arrays are these.
pub fn history_columns(out: &Outcome) -> Vec<Column> {
    let mut cols = vec![
        Column::scalar("t_s", |s| Some(s.t_s)),
        Column::scalar("separation_ft", |s| Some(s.separation_ft)),
        Column::scalar("separation_speed_ft_s", |s| Some(s.separation_speed_ft_s)),
        Column::scalar("riser_tension_lb", |s| Some(s.riser_tension_lb())),
        Column::scalar("riser_tension_filtered_lb", |s| s.riser_tension_filtered_lb),
        Column::scalar("bow", |s| s.bow),
        Column::scalar("overshoot_ft", |s| s.overshoot_ft),
        Column::scalar("tortuosity", |s| s.shape.map(|x| x.tortuosity)),
        Column::scalar("zigzag_rms_deg", |s| s.shape.map(|x| x.zigzag_rms_deg)),
        Column::scalar("zigzag_max_deg", |s| s.shape.map(|x| x.zigzag_max_deg)),
        Column::scalar("slack_fraction", |s| s.shape.map(|x| x.slack_fraction)),
        Column::scalar("deployed", |s| Some(s.deployed as f64)),
        Column::scalar("forebody_x_ft", |s| Some(s.forebody_pos.x)),
        Column::scalar("forebody_y_ft", |s| Some(s.forebody_pos.y)),
        Column::scalar("bag_x_ft", |s| Some(s.bag_pos.x)),
        Column::scalar("bag_y_ft", |s| Some(s.bag_pos.y)),
    ];
    let nodes = out.summary.line_nodes + out.summary.canopy_nodes;
    for j in 0..nodes {
        cols.push(Column {
            name: format!("n{}_x_ft", j + 1),
            kind: ColumnKind::NodeX(j),
        });
        cols.push(Column {
            name: format!("n{}_y_ft", j + 1),
            kind: ColumnKind::NodeY(j),
        });
    }
    cols
}

/// Writes one row per sample of [`history_columns`], a header first; a value not yet
/// defined is left blank. (A whole number prints without a decimal point, so the deployed
/// count reads as an integer.)
pub fn write_csv(w: &mut impl Write, out: &Outcome) -> io::Result<()> {
    let cols = history_columns(out);
    let header: Vec<&str> = cols.iter().map(|c| c.name.as_str()).collect();
    writeln!(w, "{}", header.join(","))?;
    write_rows(w, &out.timeline, &cols)
}

fn write_rows(w: &mut impl Write, tl: &Timeline, cols: &[Column]) -> io::Result<()> {
    for s in &tl.samples {
        for (i, c) in cols.iter().enumerate() {
            if i > 0 {
                w.write_all(b",")?;
            }
            if let Some(x) = c.value(s) {
                write!(w, "{x}")?;
            }
        }
        writeln!(w)?;
    }
    Ok(())
}
