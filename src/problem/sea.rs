//! `[[sea_state]]` entries (MODEL.md section 10): the irregular seas cable runs can name.

use super::bounds::{self as b, Num};
use super::checker::{Checker, entry_key};
use super::file::{AmplitudesFile, GammaFile, SeaStateFile};
use super::keys::sea_state as K;
use crate::sea::{Amplitudes, GammaRule, RaoTable, SeaState, dnv_peak_factor};
use crate::units::deg_to_rad;

/// The sea states, checked: names unique and not empty, every value in its bounds, RAO rows
/// `[omega_radps, gain]` strictly ascending in ω.
pub(super) fn validate_sea_states(c: &mut Checker, entries: &[SeaStateFile]) -> Vec<SeaState> {
    let mut out = Vec::with_capacity(entries.len());
    for (i, s) in entries.iter().enumerate() {
        let key = entry_key("sea_state", i, &s.name);
        if s.name.trim().is_empty() {
            c.fail(format!("{key}.name"), "\"\"", "must not be empty");
        }
        if entries[..i].iter().any(|q| q.name == s.name) {
            c.fail(
                format!("{key}.name"),
                format!("{:?}", s.name),
                "duplicate sea_state name",
            );
        }
        let significant_height = c.key_at(&key, &K::SIGNIFICANT_HEIGHT_M, s.significant_height_m);
        let peak_period = c.key_at(&key, &K::PEAK_PERIOD_S, s.peak_period_s);
        let (gamma, gamma_rule) = gamma(c, &key, &s.gamma, significant_height, peak_period);
        out.push(SeaState {
            name: s.name.clone(),
            significant_height,
            peak_period,
            gamma,
            gamma_rule,
            heading: deg_to_rad(c.key_at(&key, &K::HEADING_DEG, s.heading_deg)),
            components: c.int_key_at(&key, &K::COMPONENTS, s.components) as usize,
            seed: c.int_key_at(&key, &K::SEED, s.seed) as u64,
            amplitudes: match s.amplitudes {
                AmplitudesFile::Deterministic => Amplitudes::Deterministic,
                AmplitudesFile::Random => Amplitudes::Random,
            },
            rao: s
                .rao
                .as_ref()
                .and_then(|rows| rao(c, &format!("{key}.rao"), rows)),
        });
    }
    out
}

/// The sea state's γ at `key` and its rule: a number inside its bound, or `"dnv"`
/// ([`dnv_peak_factor`] of H_s and T_p); any other word refused naming the key.
fn gamma(c: &mut Checker, key: &str, g: &GammaFile, hs: f64, tp: f64) -> (f64, GammaRule) {
    match g {
        GammaFile::Number(v) => (c.key_at(key, &K::GAMMA, *v), GammaRule::Given),
        GammaFile::Rule(w) if w == "dnv" => (dnv_peak_factor(hs, tp), GammaRule::Dnv),
        GammaFile::Rule(w) => {
            c.fail(
                format!("{key}.{}", K::GAMMA.leaf()),
                format!("{w:?}"),
                &format!(
                    "must be a number in {} or \"dnv\" (DNV-RP-C205's rule from T_p/√H_s)",
                    K::GAMMA.bound()
                ),
            );
            (f64::NAN, GammaRule::Given)
        }
    }
}

/// An RAO table `[[omega_radps, gain], ...]` at `key`; `None` (and a message naming the row)
/// when it is refused.
fn rao(c: &mut Checker, key: &str, rows: &[Vec<f64>]) -> Option<RaoTable> {
    let mut pairs = Vec::with_capacity(rows.len());
    for (j, row) in rows.iter().enumerate() {
        let &[omega, gain] = row.as_slice() else {
            let shown: Vec<String> = row.iter().map(|&x| Num(x).to_string()).collect();
            c.fail(
                format!("{key}[{j}]"),
                format!("[{}]", shown.join(", ")),
                &format!("must be [omega_radps, gain] (2 numbers), got {}", row.len()),
            );
            return None;
        };
        pairs.push((omega, gain));
    }
    let table = match RaoTable::new(pairs) {
        Ok(t) => t,
        Err(e) => {
            let (at, shown) = match e {
                crate::sea::RaoError::Empty => (key.to_string(), "[]".to_string()),
                crate::sea::RaoError::NotFinite { row, .. }
                | crate::sea::RaoError::NegativeFrequency { row, .. }
                | crate::sea::RaoError::NegativeGain { row, .. }
                | crate::sea::RaoError::NotAscending { row, .. } => (
                    format!("{key}[{row}]"),
                    format!("[{}, {}]", Num(rows[row][0]), Num(rows[row][1])),
                ),
            };
            c.fail(at, shown, &e.to_string());
            return None;
        }
    };
    let before = c.errors.len();
    for (j, &(omega, gain)) in table.rows().iter().enumerate() {
        c.bounded(&format!("{key}[{j}][0]"), omega, &b::RAO_FREQUENCY_RADPS);
        c.bounded(&format!("{key}[{j}][1]"), gain, &b::RAO_GAIN);
    }
    (c.errors.len() == before).then_some(table)
}
