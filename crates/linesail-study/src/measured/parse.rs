//! Reading a data file ([`super`] documents the format). Every error names the file, the
//! line and the column, and says what is allowed.

use super::{
    Channel, EventName, FilmFrame, FilmPoint, History, Measured, MeasuredEvent, NodeLabel, COLUMNS,
};

/// A data file that cannot be read.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {}{message}", column.as_ref().map(|c| format!("column `{c}`: ")).unwrap_or_default())]
pub struct DataError {
    /// The file.
    pub file: String,
    /// Line, from 1.
    pub line: u64,
    /// The column concerned, if one is.
    pub column: Option<String>,
    /// What is wrong, and what is allowed.
    pub message: String,
}

struct At<'a> {
    file: &'a str,
    line: u64,
}

impl At<'_> {
    fn err(&self, column: Option<&str>, message: impl Into<String>) -> DataError {
        DataError {
            file: self.file.to_string(),
            line: self.line,
            // A header cell is the user's text: a long one is cut.
            column: column.map(crate::num::clip),
            message: message.into(),
        }
    }
}

fn node_label(s: &str) -> Option<NodeLabel> {
    if s.eq_ignore_ascii_case("bag") {
        return Some(NodeLabel::Bag);
    }
    let (kind, num) = s.split_at_checked(1)?;
    let i: usize = num.parse().ok().filter(|&i| i >= 1)?;
    match kind {
        "L" | "l" => Some(NodeLabel::Line(i)),
        "C" | "c" => Some(NodeLabel::Canopy(i)),
        _ => None,
    }
}

/// Reads a data file's text; `file` names it in messages and in the result.
pub fn from_csv(text: &str, file: &str) -> Result<Measured, DataError> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let csv_error = |e: csv::Error| {
        let line = e.position().map_or(1, |p| p.line());
        let message = match e.kind() {
            csv::ErrorKind::UnequalLengths {
                expected_len, len, ..
            } => format!("{len} fields, but the header has {expected_len}"),
            csv::ErrorKind::Utf8 { .. } => "not UTF-8 text".to_string(),
            _ => e.to_string(),
        };
        At { file, line }.err(None, message)
    };
    let header = reader.headers().map_err(csv_error)?.clone();
    // The reader counts the header's line from the first line, comments included; the
    // header is the first line that is neither blank nor a comment.
    let header_line = text
        .lines()
        .position(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .map_or(1, |i| i as u64 + 1);
    let at = At {
        file,
        line: header_line,
    };
    let index = column_index(&header, &at)?;
    let mut rows = Rows::new();
    let mut record = csv::StringRecord::new();
    while reader.read_record(&mut record).map_err(csv_error)? {
        let row = Row {
            at: At {
                file,
                line: record.position().map_or(0, |p| p.line()),
            },
            record: &record,
            index: &index,
        };
        rows.read(&row)?;
    }
    if rows.points.is_empty() && rows.events.is_empty() && rows.histories.iter().all(Vec::is_empty)
    {
        return Err(at.err(None, "the file has a header but no data rows"));
    }
    Ok(rows.into_measured(file))
}

/// Where each of [`COLUMNS`] is in the header, checked: every column known, none twice,
/// `t_s` there.
fn column_index(
    header: &csv::StringRecord,
    at: &At,
) -> Result<[Option<usize>; COLUMNS.len()], DataError> {
    let mut index = [None; COLUMNS.len()];
    for (i, name) in header.iter().enumerate() {
        let Some(k) = COLUMNS.iter().position(|&c| c == name) else {
            return Err(at.err(
                Some(name),
                format!("unknown column; the columns are {}", COLUMNS.join(", ")),
            ));
        };
        if index[k].replace(i).is_some() {
            return Err(at.err(Some(name), "appears twice in the header"));
        }
    }
    if index[0].is_none() {
        return Err(at.err(
            None,
            format!(
                "the header has no `t_s` column (every row needs a time); the columns are {}",
                COLUMNS.join(", ")
            ),
        ));
    }
    Ok(index)
}

/// One data row, where it is, and where its columns are.
struct Row<'a> {
    at: At<'a>,
    record: &'a csv::StringRecord,
    index: &'a [Option<usize>; COLUMNS.len()],
}

impl Row<'_> {
    /// The cell of column `name`, if the file has that column and the cell is not empty.
    fn cell(&self, name: &str) -> Option<&str> {
        self.index[COLUMNS.iter().position(|&c| c == name).expect("a column")]
            .and_then(|i| self.record.get(i))
            .filter(|s| !s.is_empty())
    }

    /// The number in column `name` (`what` says what it holds, for the message), if any.
    fn number(&self, name: &str, what: &str) -> Result<Option<f64>, DataError> {
        let Some(s) = self.cell(name) else {
            return Ok(None);
        };
        match s.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(Some(v)),
            _ => Err(self.at.err(
                Some(name),
                format!("`{}` is not a number; {what}", crate::num::clip(s)),
            )),
        }
    }
}

/// What the rows read so far hold: film points with their times, each channel's samples,
/// the timed events.
struct Rows {
    points: Vec<(f64, FilmPoint)>,
    histories: Vec<Vec<[f64; 2]>>,
    events: Vec<MeasuredEvent>,
}

impl Rows {
    fn new() -> Self {
        Self {
            points: Vec::new(),
            histories: vec![Vec::new(); Channel::ALL.len()],
            events: Vec::new(),
        }
    }

    /// Reads one row: an event, or a film point and measured values.
    fn read(&mut self, row: &Row) -> Result<(), DataError> {
        let at = &row.at;
        let t = row
            .number("t_s", "a time in s, >= 0")?
            .ok_or_else(|| at.err(Some("t_s"), "empty; every row needs a time in s"))?;
        if t < 0.0 {
            return Err(at.err(
                Some("t_s"),
                format!("{t} s is before the start; times are >= 0 s"),
            ));
        }
        let x = row.number("x_ft", "a film point's x in ft")?;
        let y = row.number("y_ft", "a film point's y in ft")?;
        let node = row.cell("node");
        let values: Vec<Option<f64>> = Channel::ALL
            .iter()
            .map(|c| {
                row.number(
                    c.column(),
                    &format!("the measured {} (or an empty cell)", c.label()),
                )
            })
            .collect::<Result<_, _>>()?;
        if let Some(s) = values[0].filter(|&v| v < 0.0) {
            return Err(at.err(Some("separation_ft"), format!("{s} ft: a distance is >= 0")));
        }
        let band = row.number("band_s", "an event time's uncertainty in s, >= 0")?;
        if let Some(name) = row.cell("event") {
            let marked = x.is_some() || y.is_some() || node.is_some();
            let event = self.event(
                at,
                name,
                t,
                band,
                marked || values.iter().any(Option::is_some),
            )?;
            self.events.push(event);
            return Ok(());
        }
        if band.is_some() {
            return Err(at.err(
                Some("band_s"),
                "a band belongs to an event; this row has no `event`",
            ));
        }
        if let Some(p) = film_point(at, x, y, node, &values)? {
            self.points.push((t, p));
        }
        for (h, v) in self.histories.iter_mut().zip(&values) {
            if let Some(v) = v {
                h.push([t, *v]);
            }
        }
        Ok(())
    }

    /// The event a row names at `t`, checked: known, on a row of its own (`other`: the row
    /// holds anything else), a band >= 0, timed once.
    fn event(
        &self,
        at: &At,
        name: &str,
        t: f64,
        band: Option<f64>,
        other: bool,
    ) -> Result<MeasuredEvent, DataError> {
        let name = match name {
            "line_stretch" => EventName::LineStretch,
            "canopy_stretch" => EventName::CanopyStretch,
            other => {
                return Err(at.err(
                    Some("event"),
                    format!(
                        "unknown event `{}`; the events are line_stretch and canopy_stretch",
                        crate::num::clip(other)
                    ),
                ))
            }
        };
        if other {
            return Err(at.err(
                Some("event"),
                "an event row holds only t_s, event and band_s; put film points and measured values on rows of their own",
            ));
        }
        let band_s = band.unwrap_or(0.0);
        if band_s < 0.0 {
            return Err(at.err(
                Some("band_s"),
                format!("{band_s} s; a band's half-width is >= 0"),
            ));
        }
        if self.events.iter().any(|e| e.name == name) {
            return Err(at.err(
                Some("event"),
                format!("`{}` is timed twice; give each event once", name.key()),
            ));
        }
        Ok(MeasuredEvent {
            name,
            t_s: t,
            band_s,
        })
    }

    /// The data: film points in frames by time (a stable sort keeps the file's order
    /// within a frame), and each channel with samples, by time.
    fn into_measured(self, file: &str) -> Measured {
        let mut points = self.points;
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut frames: Vec<FilmFrame> = Vec::new();
        for (t_s, p) in points {
            match frames.last_mut() {
                Some(f) if f.t_s == t_s => f.points.push(p),
                _ => frames.push(FilmFrame {
                    t_s,
                    points: vec![p],
                }),
            }
        }
        let histories = Channel::ALL
            .iter()
            .zip(self.histories)
            .filter(|(_, p)| !p.is_empty())
            .map(|(&channel, mut points)| {
                points.sort_by(|a, b| a[0].total_cmp(&b[0]));
                History { channel, points }
            })
            .collect();
        Measured {
            name: file.to_string(),
            frames,
            histories,
            events: self.events,
        }
    }
}

/// A row's film point, checked: both coordinates or neither, a node label only with them;
/// a row without one must hold a measured value.
fn film_point(
    at: &At,
    x: Option<f64>,
    y: Option<f64>,
    node: Option<&str>,
    values: &[Option<f64>],
) -> Result<Option<FilmPoint>, DataError> {
    match (x, y) {
        (Some(x_ft), Some(y_ft)) => {
            let node = match node {
                None => None,
                Some(s) => Some(node_label(s).ok_or_else(|| {
                    at.err(
                        Some("node"),
                        format!("`{}` is not a body; use bag, L1..L<n_L> (line node), C1..C<n_C> (canopy node) or leave it empty", crate::num::clip(s)),
                    )
                })?),
            };
            Ok(Some(FilmPoint {
                x_ft,
                y_ft,
                node,
                line: at.line as usize,
            }))
        }
        (None, None) => {
            if node.is_some() {
                return Err(at.err(
                    Some("node"),
                    "a node label belongs to a film point; this row has no x_ft and y_ft",
                ));
            }
            if values.iter().all(Option::is_none) {
                return Err(at.err(None, "the row holds no film point, measured value or event"));
            }
            Ok(None)
        }
        (Some(_), None) => {
            Err(at.err(Some("y_ft"), "empty; a film point needs both x_ft and y_ft"))
        }
        (None, Some(_)) => {
            Err(at.err(Some("x_ft"), "empty; a film point needs both x_ft and y_ft"))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bad(text: &str) -> String {
        from_csv(text, "d.csv").unwrap_err().to_string()
    }

    #[test]
    fn a_file_of_every_kind_reads_into_frames_histories_and_events() {
        let text = "# a comment\n\
            t_s, x_ft, y_ft, node, separation_ft, event, band_s\n\
            0.20, -5.0, 1.0, bag, 5.1, ,\n\
            0.10, -2.0, 0.5, L3, , ,\n\
            0.10, -1.0, 0.2, , 2.0, ,\n\
            # another\n\
            0.33, , , , , line_stretch, 0.02\n";
        let m = from_csv(text, "d.csv").unwrap();
        assert_eq!(m.frames.len(), 2);
        assert_eq!(m.frames[0].t_s, 0.10);
        assert_eq!(m.frames[0].points[0].node, Some(NodeLabel::Line(3)));
        assert_eq!(m.frames[0].points[0].line, 4);
        assert_eq!(m.frames[0].points[1].node, None);
        assert_eq!(m.frames[1].points[0].node, Some(NodeLabel::Bag));
        let sep = m.history(Channel::Separation).unwrap();
        assert_eq!(sep.points, vec![[0.10, 2.0], [0.20, 5.1]]);
        assert!(m.history(Channel::RiserTension).is_none());
        assert_eq!(
            m.events,
            vec![MeasuredEvent {
                name: EventName::LineStretch,
                t_s: 0.33,
                band_s: 0.02
            }]
        );
    }

    #[test]
    fn bad_files_name_the_file_line_and_column_and_what_is_allowed() {
        let h = "t_s,x_ft,y_ft,node,separation_ft,event,band_s\n";
        let cases = [
            ("t_s,speed\n0,1\n", "d.csv:1: column `speed`: unknown column; the columns are t_s, x_ft"),
            ("t_s,t_s\n0,1\n", "d.csv:1: column `t_s`: appears twice"),
            ("x_ft,y_ft\n1,2\n", "d.csv:1: the header has no `t_s` column"),
            (&format!("{h}0.1,1,2,,,,\n0.2,abc,2,,,,\n"), "d.csv:3: column `x_ft`: `abc` is not a number"),
            (&format!("{h},1,2,,,,\n"), "d.csv:2: column `t_s`: empty; every row needs a time"),
            (&format!("{h}-0.1,1,2,,,,\n"), "d.csv:2: column `t_s`: -0.1 s is before the start"),
            (&format!("{h}0.1,1,,,,,\n"), "d.csv:2: column `y_ft`: empty; a film point needs both"),
            (&format!("{h}0.1,1,2,L0,,,\n"), "d.csv:2: column `node`: `L0` is not a body; use bag, L1"),
            (&format!("{h}0.1,,,bag,,,\n"), "d.csv:2: column `node`: a node label belongs to a film point"),
            (&format!("{h}0.1,,,,-3,,\n"), "d.csv:2: column `separation_ft`: -3 ft: a distance is >= 0"),
            (&format!("{h}0.1,,,,,,\n"), "d.csv:2: the row holds no film point"),
            (&format!("{h}0.3,,,,,stretch,\n"), "d.csv:2: column `event`: unknown event `stretch`; the events are line_stretch and canopy_stretch"),
            (&format!("{h}0.3,1,2,,,line_stretch,\n"), "d.csv:2: column `event`: an event row holds only"),
            (&format!("{h}0.3,,,,,line_stretch,-1\n"), "d.csv:2: column `band_s`: -1 s; a band's half-width is >= 0"),
            (&format!("{h}0.3,,,,,line_stretch,\n0.4,,,,,line_stretch,\n"), "d.csv:3: column `event`: `line_stretch` is timed twice"),
            (&format!("{h}0.3,,,,2,,0.1\n"), "d.csv:2: column `band_s`: a band belongs to an event"),
            (&format!("{h}0.3,1,2\n"), "d.csv:2: 3 fields, but the header has 7"),
            (&format!("# only\n{h}"), "d.csv:2: the file has a header but no data rows"),
            (&format!("{h}0.1,inf,2,,,,\n"), "d.csv:2: column `x_ft`: `inf` is not a number"),
            (&format!("{h}0.1,{},2,,,,\n", "9".repeat(5_000_000)), "d.csv:2: column `x_ft`: `9999999999999999999999999999999999999999... (5000000 characters)` is not a number"),
        ];
        for (text, want) in cases {
            let got = bad(text);
            assert!(
                got.starts_with(want),
                "for {text:?}\n got: {got}\nwant: {want}"
            );
        }
    }
}
