//! Tables as the command line prints them: columns right-aligned to their widest cell, and,
//! where the table is wider than the terminal, its columns split into blocks that fit, each
//! block printed under the row labels (docs/guide/cli.md, "Tables").

/// A table: a label column, then columns of cells.
#[derive(Debug, Clone, Default)]
pub struct Table {
    /// The label column's heading.
    pub corner: String,
    /// Each column's heading.
    pub headings: Vec<String>,
    /// Each row: its label, then one cell per column.
    pub rows: Vec<(String, Vec<String>)>,
}

/// Spaces before every line of a table.
const INDENT: &str = "  ";

impl Table {
    /// The table as lines of at most `width` characters where it can (a block holds at
    /// least one column, however narrow the width), or on one block where `width` is
    /// `None`.
    pub fn render(&self, width: Option<usize>) -> String {
        let chars = |s: &String| s.chars().count();
        let label_w = self
            .rows
            .iter()
            .map(|(l, _)| chars(l))
            .chain([chars(&self.corner)])
            .max()
            .unwrap_or(0);
        let col_w: Vec<usize> = (0..self.headings.len())
            .map(|c| {
                self.rows
                    .iter()
                    .filter_map(|(_, cells)| cells.get(c).map(chars))
                    .chain([chars(&self.headings[c])])
                    .max()
                    .unwrap_or(0)
            })
            .collect();
        // The label, its bar, then each column with a space before it.
        let lead = INDENT.len() + label_w + 2;
        let mut blocks: Vec<std::ops::Range<usize>> = Vec::new();
        let mut start = 0;
        let mut used = lead;
        for (c, w) in col_w.iter().enumerate() {
            let fits = width.is_none_or(|width| used + 1 + w <= width);
            if !fits && c > start {
                blocks.push(start..c);
                start = c;
                used = lead;
            }
            used += 1 + w;
        }
        blocks.push(start..col_w.len());
        let mut out = String::new();
        for (b, cols) in blocks.iter().enumerate() {
            if b > 0 {
                out.push('\n');
            }
            let line = |label: &str, cells: &dyn Fn(usize) -> String| {
                let mut l = format!("{INDENT}{label:>label_w$} |");
                for c in cols.clone() {
                    let w = col_w[c];
                    l.push_str(&format!(" {:>w$}", cells(c)));
                }
                l.trim_end().to_string() + "\n"
            };
            out.push_str(&line(&self.corner, &|c| self.headings[c].clone()));
            for (label, cells) in &self.rows {
                out.push_str(&line(label, &|c| cells.get(c).cloned().unwrap_or_default()));
            }
        }
        out
    }
}

/// The width tables wrap to: `COLUMNS` where set (as shells and `ls` take it), else the
/// terminal's where standard output is one; `None` (one block) when it is a file or a pipe.
pub fn width() -> Option<usize> {
    if let Some(c) = std::env::var("COLUMNS")
        .ok()
        .and_then(|c| c.trim().parse::<usize>().ok())
        .filter(|&c| c > 0)
    {
        return Some(c);
    }
    console::Term::stdout()
        .size_checked()
        .map(|(_, cols)| usize::from(cols))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Table {
        Table {
            corner: "y".into(),
            headings: (0..6).map(|i| format!("{}.0", i * 10)).collect(),
            rows: vec![
                ("1.5".into(), (0..6).map(|i| format!("{i}.25")).collect()),
                ("0.5".into(), (0..6).map(|i| format!("{i}.75*")).collect()),
            ],
        }
    }

    #[test]
    fn a_table_that_fits_is_one_block_of_aligned_columns() {
        let t = sample().render(None);
        let lines: Vec<&str> = t.lines().collect();
        assert_eq!(lines.len(), 3, "{t}");
        assert_eq!(lines[0], "    y |   0.0  10.0  20.0  30.0  40.0  50.0");
        assert_eq!(lines[2], "  0.5 | 0.75* 1.75* 2.75* 3.75* 4.75* 5.75*");
    }

    #[test]
    fn a_wide_table_wraps_into_blocks_within_the_width() {
        let t = sample().render(Some(20));
        assert!(t.lines().all(|l| l.chars().count() <= 20), "{t}");
        let blocks: Vec<&str> = t.split("\n\n").collect();
        assert_eq!(blocks.len(), 3, "{t}");
        assert!(blocks[1].starts_with("    y |  20.0  30.0\n"), "{t}");
        // Every cell is printed once, under its own heading.
        assert_eq!(t.matches(".75*").count(), 6);
    }

    #[test]
    fn a_width_under_one_column_still_prints_each_column() {
        let t = sample().render(Some(5));
        assert_eq!(t.split("\n\n").count(), 6, "{t}");
    }
}
