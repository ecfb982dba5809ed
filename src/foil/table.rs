//! A foil table file: `reynolds,alpha_deg,cl,cd`, one block of rows per Reynolds number (α
//! ascending within a block, blocks in ascending Re), `#` comment lines (MODEL.md section 8).

use std::sync::Arc;

/// The built-in NACA 0018 table (Sheldahl & Klimas, SAND80-2114, 1981; `problems/foils/`).
pub const NACA0018_CSV: &str = include_str!("../../problems/foils/naca0018.csv");

/// A bad foil file: which file, which line (1-based; 0 for the whole file) and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}:{line}: {reason}")]
pub struct FoilError {
    pub file: String,
    pub line: usize,
    pub reason: String,
}

/// One Reynolds number's section data, on the rows with α ≥ 0 (a node at α = 0 included).
#[derive(Debug, Clone, PartialEq)]
pub struct ReynoldsBlock {
    pub reynolds: f64,
    /// log₁₀ Re, for the interpolation in log Re.
    pub log10_reynolds: f64,
    /// α nodes, rad, strictly ascending from 0.
    pub alpha: Vec<f64>,
    /// C_L at the nodes.
    pub cl: Vec<f64>,
    /// C_D at the nodes.
    pub cd: Vec<f64>,
    /// The file line of the block's first row (for messages).
    pub line: usize,
}

/// A validated foil table: blocks in ascending Reynolds number.
#[derive(Debug, Clone, PartialEq)]
pub struct FoilTable {
    /// Where it came from (a path, or `naca0018` for the built-in table).
    pub name: String,
    pub blocks: Vec<ReynoldsBlock>,
    /// (A, e) when the blocks are the finite-span transform of the file's section data.
    pub finite_span: Option<(f64, f64)>,
}

/// One row as read: its line, α in radians and as written (for messages), c_l, c_d.
#[derive(Debug, Clone, Copy)]
struct Row {
    line: usize,
    alpha: f64,
    alpha_deg: f64,
    cl: f64,
    cd: f64,
}

/// The rows of one block.
type Rows = Vec<Row>;

impl FoilTable {
    /// The built-in NACA 0018 table.
    pub fn naca0018() -> Arc<FoilTable> {
        static TABLE: std::sync::OnceLock<Arc<FoilTable>> = std::sync::OnceLock::new();
        TABLE
            .get_or_init(|| {
                Arc::new(
                    FoilTable::parse(NACA0018_CSV, "naca0018")
                        .expect("the built-in NACA 0018 table is valid"),
                )
            })
            .clone()
    }

    /// Parses and validates a table; `name` names it in errors. Every block needs ≥ 2 rows,
    /// α strictly ascending, finite numbers, and rows on both sides of 0 (or at 0).
    pub fn parse(text: &str, name: &str) -> Result<FoilTable, FoilError> {
        let err = |line: usize, reason: String| FoilError {
            file: name.to_string(),
            line,
            reason,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        match lines.next() {
            Some((_, h)) if h.replace(' ', "") == "reynolds,alpha_deg,cl,cd" => {}
            Some((n, h)) => {
                return Err(err(
                    n,
                    format!("expected the header `reynolds,alpha_deg,cl,cd`, found `{h}`"),
                ));
            }
            None => {
                return Err(err(
                    0,
                    "no data (expected `reynolds,alpha_deg,cl,cd` rows)".into(),
                ));
            }
        }
        let mut groups: Vec<(f64, Rows)> = Vec::new();
        for (n, l) in lines {
            let fields: Vec<&str> = l.split(',').map(str::trim).collect();
            if fields.len() != 4 {
                return Err(err(n, format!("expected 4 fields, found {}", fields.len())));
            }
            let mut v = [0.0; 4];
            for (k, (f, name)) in fields
                .iter()
                .zip(["reynolds", "alpha_deg", "cl", "cd"])
                .enumerate()
            {
                v[k] = match f.parse::<f64>() {
                    Ok(x) if x.is_finite() => x,
                    _ => return Err(err(n, format!("{name} = `{f}`: not a finite number"))),
                };
            }
            let [re, alpha_deg, cl, cd] = v;
            if re <= 0.0 {
                return Err(err(n, format!("reynolds = {re}: must be > 0")));
            }
            if !(-180.0..=180.0).contains(&alpha_deg) {
                return Err(err(
                    n,
                    format!("alpha_deg = {alpha_deg}: must be within [-180, 180]"),
                ));
            }
            if cd < 0.0 {
                return Err(err(n, format!("cd = {cd}: must be >= 0")));
            }
            let row = Row {
                line: n,
                alpha: alpha_deg.to_radians(),
                alpha_deg,
                cl,
                cd,
            };
            match groups.last_mut() {
                Some((r, rows)) if *r == re => {
                    let prev = *rows.last().expect("a group has a row");
                    // Ascending in radians, the nodes' own unit (two degree values an ulp
                    // apart can share one).
                    if row.alpha <= prev.alpha {
                        return Err(err(
                            n,
                            format!(
                                "alpha_deg = {alpha_deg}: must be above the previous row's {} (ascending within a block)",
                                prev.alpha_deg
                            ),
                        ));
                    }
                    rows.push(row);
                }
                Some((r, _)) if re < *r => {
                    return Err(err(
                        n,
                        format!(
                            "reynolds = {re}: blocks must come in ascending Reynolds number (after {r})"
                        ),
                    ));
                }
                _ => groups.push((re, vec![row])),
            }
        }
        if groups.is_empty() {
            return Err(err(0, "no data rows".into()));
        }
        let blocks = groups
            .into_iter()
            .map(|(re, rows)| symmetric_block(re, &rows).map_err(|(l, r)| err(l, r)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(FoilTable {
            name: name.to_string(),
            blocks,
            finite_span: None,
        })
    }

    /// The smallest largest-α over the blocks, rad: the table covers [−α, α] at every Re.
    pub fn coverage(&self) -> f64 {
        self.blocks
            .iter()
            .map(|b| *b.alpha.last().expect("blocks have nodes"))
            .fold(f64::INFINITY, f64::min)
    }

    /// The lifting-line finite-span transform of MODEL.md section 8 with effective aspect
    /// ratio `aspect_ratio` and span efficiency `efficiency`: node by node α₃ = α + c_l/(π e A),
    /// C_D = c_d + c_l²/(π e A). An error names the block whose α₃ is not strictly increasing.
    pub fn with_finite_span(
        &self,
        aspect_ratio: f64,
        efficiency: f64,
    ) -> Result<FoilTable, FoilError> {
        for (what, v) in [
            ("aspect ratio A", aspect_ratio),
            ("span efficiency e", efficiency),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(FoilError {
                    file: self.name.clone(),
                    line: 0,
                    reason: format!("the finite-span transform needs a finite {what} > 0, got {v}"),
                });
            }
        }
        let k = 1.0 / (std::f64::consts::PI * efficiency * aspect_ratio);
        let mut out = self.clone();
        out.finite_span = Some((aspect_ratio, efficiency));
        for b in &mut out.blocks {
            for i in 0..b.alpha.len() {
                b.alpha[i] += b.cl[i] * k;
                b.cd[i] += b.cl[i] * b.cl[i] * k;
            }
            if let Some(i) = (1..b.alpha.len()).find(|&i| b.alpha[i] <= b.alpha[i - 1]) {
                return Err(FoilError {
                    file: self.name.clone(),
                    line: b.line,
                    reason: format!(
                        "the finite-span transform (A = {aspect_ratio}, e = {efficiency}) folds the block at Re = {}: α₃ falls from {:.3}° to {:.3}° near α = {:.1}°",
                        b.reynolds,
                        b.alpha[i - 1].to_degrees(),
                        b.alpha[i].to_degrees(),
                        self.blocks_at(b.reynolds)
                            .map_or(0.0, |o| o.alpha[i].to_degrees())
                    ),
                });
            }
        }
        Ok(out)
    }

    fn blocks_at(&self, re: f64) -> Option<&ReynoldsBlock> {
        self.blocks.iter().find(|b| b.reynolds == re)
    }
}

/// The α ≥ 0 part of one block, with a node at α = 0 (C_L = 0 there by symmetry; C_D
/// interpolated between the rows around 0 when the file has none at 0).
fn symmetric_block(re: f64, rows: &Rows) -> Result<ReynoldsBlock, (usize, String)> {
    let first = rows[0].line;
    if rows.len() < 2 {
        return Err((
            first,
            format!(
                "the block at Re = {re} has {} row; needs at least 2",
                rows.len()
            ),
        ));
    }
    let Some(k) = rows.iter().position(|r| r.alpha >= 0.0) else {
        return Err((
            first,
            format!("the block at Re = {re} has no row with alpha_deg >= 0"),
        ));
    };
    let mut alpha = Vec::with_capacity(rows.len() - k + 1);
    let mut cl = Vec::with_capacity(alpha.capacity());
    let mut cd = Vec::with_capacity(alpha.capacity());
    if rows[k].alpha > 0.0 {
        if k == 0 {
            return Err((
                first,
                format!(
                    "the block at Re = {re} starts at alpha_deg = {} > 0: it must reach 0 (or below)",
                    rows[0].alpha_deg
                ),
            ));
        }
        let (a, b) = (rows[k - 1], rows[k]);
        let w = -a.alpha / (b.alpha - a.alpha);
        alpha.push(0.0);
        cl.push(0.0);
        cd.push(a.cd + w * (b.cd - a.cd));
    }
    for r in &rows[k..] {
        alpha.push(r.alpha);
        cl.push(if r.alpha == 0.0 { 0.0 } else { r.cl });
        cd.push(r.cd);
    }
    if alpha.len() < 2 {
        return Err((
            first,
            format!("the block at Re = {re} has a single node at alpha_deg >= 0; needs at least 2"),
        ));
    }
    Ok(ReynoldsBlock {
        reynolds: re,
        log10_reynolds: re.log10(),
        alpha,
        cl,
        cd,
        line: first,
    })
}
