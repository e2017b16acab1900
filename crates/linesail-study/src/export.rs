//! Exports: the sampled time history as CSV, and pictures as PNG (their encoding and the
//! size option), for the command line and the app alike.

use crate::sim::{Outcome, Timeline};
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

fn num(w: &mut impl Write, v: Option<f64>) -> io::Result<()> {
    match v {
        Some(x) => write!(w, ",{x}"),
        None => write!(w, ","),
    }
}

/// Writes one row per sample: time, separation, riser tension (raw, and through the case's
/// telemetry filter: blank when it has none), sail measures, the lines'
/// shape (tortuosity, zigzag, slack fraction), deployed
/// count, forebody, bag and every chain node's position (blank until deployed), ft.
pub fn write_csv(w: &mut impl Write, out: &Outcome) -> io::Result<()> {
    let nodes = out.summary.line_nodes + out.summary.canopy_nodes;
    write!(
        w,
        "t_s,separation_ft,separation_speed_ft_s,riser_tension_lb,riser_tension_filtered_lb,bow,overshoot_ft,tortuosity,zigzag_rms_deg,zigzag_max_deg,slack_fraction,deployed,forebody_x_ft,forebody_y_ft,bag_x_ft,bag_y_ft"
    )?;
    for j in 1..=nodes {
        write!(w, ",n{j}_x_ft,n{j}_y_ft")?;
    }
    writeln!(w)?;
    write_rows(w, &out.timeline, nodes)
}

fn write_rows(w: &mut impl Write, tl: &Timeline, nodes: usize) -> io::Result<()> {
    for s in &tl.samples {
        write!(
            w,
            "{},{},{},{}",
            s.t_s,
            s.separation_ft,
            s.separation_speed_ft_s,
            s.riser_tension_lb()
        )?;
        num(w, s.riser_tension_filtered_lb)?;
        num(w, s.bow)?;
        num(w, s.overshoot_ft)?;
        num(w, s.shape.map(|x| x.tortuosity))?;
        num(w, s.shape.map(|x| x.zigzag_rms_deg))?;
        num(w, s.shape.map(|x| x.zigzag_max_deg))?;
        num(w, s.shape.map(|x| x.slack_fraction))?;
        write!(
            w,
            ",{},{},{},{},{}",
            s.deployed, s.forebody_pos.x, s.forebody_pos.y, s.bag_pos.x, s.bag_pos.y
        )?;
        for j in 0..nodes {
            match s.nodes.get(j) {
                Some(p) => write!(w, ",{},{}", p.x, p.y)?,
                None => write!(w, ",,")?,
            }
        }
        writeln!(w)?;
    }
    Ok(())
}
