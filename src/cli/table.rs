//! Plain-text tables for the terminal.

use towfish_opt::report::tables::TableData;

/// A table of right-aligned columns under a header; the first column is left-aligned. A
/// header's unit ("u [m/s]") goes on a second header line under its name, so a column is as
/// wide as its widest value or name, not name and unit together.
pub struct Table(TableData);

/// "u [m/s]" → ("u", "[m/s]"); a header without a trailing unit keeps an empty unit.
pub fn split_unit(h: &str) -> (&str, &str) {
    match h.rfind(" [") {
        Some(i) if h.ends_with(']') => (&h[..i], &h[i + 1..]),
        _ => (h, ""),
    }
}

impl Table {
    /// A table of a [`TableData`] (units in its header as in [`split_unit`]).
    pub fn from_data(t: TableData) -> Self {
        Self(t)
    }

    pub fn render(&self) -> String {
        let n = self.0.header().len();
        let (names, units): (Vec<String>, Vec<String>) = self
            .0
            .header()
            .iter()
            .map(|h| {
                let (name, unit) = split_unit(h);
                (name.to_string(), unit.to_string())
            })
            .unzip();
        let with_units = units.iter().any(|u| !u.is_empty());
        let mut w = vec![0; n];
        for r in [&names, &units].into_iter().chain(self.0.rows()) {
            for (i, c) in r.iter().enumerate().take(n) {
                w[i] = w[i].max(c.chars().count());
            }
        }
        let line = |r: &Vec<String>| {
            let cells: Vec<String> = r
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    if i == 0 {
                        format!("{c:<width$}", width = w[i])
                    } else {
                        format!("{c:>width$}", width = w[i])
                    }
                })
                .collect();
            cells.join("  ").trim_end().to_string()
        };
        let mut out = line(&names);
        out.push('\n');
        if with_units {
            out.push_str(&line(&units));
            out.push('\n');
        }
        out.push_str(
            &w.iter()
                .map(|&k| "-".repeat(k))
                .collect::<Vec<_>>()
                .join("  "),
        );
        out.push('\n');
        for r in self.0.rows() {
            out.push_str(&line(r));
            out.push('\n');
        }
        out
    }
}

/// `text` broken at spaces into lines of at most `width` characters (a longer word on a line
/// of its own).
pub fn wrap(text: &str, width: usize) -> String {
    let mut out = String::new();
    let mut line = 0;
    for word in text.split_whitespace() {
        let n = word.chars().count();
        if line > 0 && line + 1 + n > width {
            out.push('\n');
            line = 0;
        } else if line > 0 {
            out.push(' ');
            line += 1;
        }
        out.push_str(word);
        line += n;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use towfish_opt::report::tables::Columns;

    #[test]
    fn units_go_on_a_second_header_line() {
        let t = Table::from_data(
            Columns::<()>::new()
                .col("condition", |_| "nominal".into())
                .col("u [m/s]", |_| "1.50".into())
                .col("C_L,u", |_| "0.5".into())
                .table([()]),
        );
        let text = t.render();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], "condition      u  C_L,u");
        assert_eq!(lines[1], "           [m/s]");
        assert_eq!(lines[3], "nominal     1.50    0.5");
        assert_eq!(split_unit("θ_d [deg]"), ("θ_d", "[deg]"));
        assert_eq!(split_unit("table / linear"), ("table / linear", ""));
    }
}
