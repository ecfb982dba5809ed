//! Every numeric problem-file key, declared once: its path, unit, default, plausibility bound,
//! one-line doc and report symbol. The serde defaults of [`super::file`], the bounds checks of
//! the validator (with their messages), the report's inputs table and the key reference in
//! `docs/problem-file.md` ([`reference`]) all read these declarations.
//!
//! Adding a key: declare it in the module of its table, list it in that module's `ALL`, add the
//! field to the file struct (with `#[serde(default = ...)]` from [`defaults!`] when it has a
//! default), check it where it is converted (`c.key(&K::NEW_KEY, v.new_key)`) and run the
//! reference test with `TOWFISH_BLESS=1`.

mod body;
mod design;
mod reference;
pub mod requirements;
mod runs;
mod search;
mod tether;

pub use body::{actuator, controller, elevators, fins, tow, vehicle, water};
pub use design::{envelope, placement, point, simulation};
pub use reference::{REFERENCE_BEGIN, REFERENCE_END, joined_name, reference};
pub use runs::{disturbances, heave, roll_moments, scenario, side_forces, yaw_moments};
pub use search::tuning;
pub use tether::{cable, sea_state};

use super::bounds::Bound;

/// What values a key takes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// A real number (or each end or element of an array of them) inside the bound.
    Real(Bound),
    /// An integer in `[lo, hi]`.
    Int(i64, i64),
    /// Anything of its type (a flag).
    Any,
    /// One of these words (a string key: `amplitudes = "random"`).
    Choice(&'static [&'static str]),
}

/// What a key is when the file leaves it out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Default {
    /// The file must give it.
    Required,
    /// Unset, the text says what applies (`"2 × elevators.area_m2"`).
    Unset(&'static str),
    Real(f64),
    Int(i64),
    Reals(&'static [f64]),
    Flag(bool),
    /// A word of a [`Range::Choice`] key.
    Word(&'static str),
}

/// One problem-file key.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Key {
    /// Path from the file's root, entries of arrays of tables without their index
    /// (`vehicle.mass_kg`, `scenario.horizon_s`).
    pub path: &'static str,
    /// The unit as reports and docs write it (`kg·m²`; "" for none).
    pub unit: &'static str,
    pub range: Range,
    pub default: Default,
    /// The quantity, as the report's inputs table names it (`pitch inertia about CB`).
    pub name: &'static str,
    /// Its symbol in MODEL.md and the report (`I_y`; "" for none).
    pub symbol: &'static str,
    /// One line for the key reference.
    pub doc: &'static str,
}

impl Key {
    /// A required real key inside `bound`.
    pub const fn real(path: &'static str, bound: Bound, unit: &'static str) -> Self {
        Self {
            path,
            unit,
            range: Range::Real(bound),
            default: Default::Required,
            name: "",
            symbol: "",
            doc: "",
        }
    }

    /// A required integer key in `[lo, hi]`.
    pub const fn int(path: &'static str, (lo, hi): (i64, i64)) -> Self {
        Self {
            range: Range::Int(lo, hi),
            ..Self::real(path, Bound::closed(0.0, 0.0, ""), "")
        }
    }

    /// A flag (`true`/`false`).
    pub const fn flag(path: &'static str, default: bool) -> Self {
        Self {
            range: Range::Any,
            default: Default::Flag(default),
            ..Self::real(path, Bound::closed(0.0, 0.0, ""), "")
        }
    }

    /// A string key taking one of `words`, the first its default.
    pub const fn choice(path: &'static str, words: &'static [&'static str]) -> Self {
        Self {
            range: Range::Choice(words),
            default: Default::Word(words[0]),
            ..Self::real(path, Bound::closed(0.0, 0.0, ""), "")
        }
    }

    /// The value when the file leaves the key out.
    pub const fn or(self, default: Default) -> Self {
        Self { default, ..self }
    }

    /// Optional: unset means what `meaning` says.
    pub const fn unset(self, meaning: &'static str) -> Self {
        self.or(Default::Unset(meaning))
    }

    /// The report's name and symbol of the quantity.
    pub const fn shown(self, name: &'static str, symbol: &'static str) -> Self {
        Self {
            name,
            symbol,
            ..self
        }
    }

    /// The one-line doc.
    pub const fn doc(self, doc: &'static str) -> Self {
        Self { doc, ..self }
    }

    /// The bound of a real key.
    pub const fn bound(&self) -> &Bound {
        match &self.range {
            Range::Real(b) => b,
            _ => panic!("not a real-valued key"),
        }
    }

    /// The `[lo, hi]` of an integer key.
    pub const fn int_range(&self) -> (i64, i64) {
        match self.range {
            Range::Int(lo, hi) => (lo, hi),
            _ => panic!("not an integer key"),
        }
    }

    /// The real default (a compile-time error in a `const` when it has none).
    pub const fn real_default(&self) -> f64 {
        match self.default {
            Default::Real(x) => x,
            _ => panic!("no real default"),
        }
    }

    /// The integer default.
    pub const fn int_default(&self) -> i64 {
        match self.default {
            Default::Int(x) => x,
            _ => panic!("no integer default"),
        }
    }

    /// A table column's head: symbol and unit (`u [m/s]`).
    pub fn head(&self) -> String {
        format!("{} [{}]", self.symbol, self.unit)
    }

    /// The key's name inside its table (`mass_kg`).
    pub fn leaf(&self) -> &'static str {
        self.path.rsplit('.').next().unwrap_or(self.path)
    }

    /// The key's table (`vehicle`; "" at the root).
    pub fn table(&self) -> &'static str {
        self.path.rsplit_once('.').map_or("", |(t, _)| t)
    }
}

/// A value serde can take from a key's [`Default`].
pub trait FromDefault {
    fn from_default(key: &Key) -> Self;
}

impl FromDefault for f64 {
    fn from_default(key: &Key) -> Self {
        key.real_default()
    }
}

impl FromDefault for i64 {
    fn from_default(key: &Key) -> Self {
        key.int_default()
    }
}

impl FromDefault for Vec<f64> {
    fn from_default(key: &Key) -> Self {
        match key.default {
            Default::Reals(x) => x.to_vec(),
            _ => panic!("{} has no array default", key.path),
        }
    }
}

impl FromDefault for bool {
    fn from_default(key: &Key) -> Self {
        match key.default {
            Default::Flag(x) => x,
            _ => panic!("{} has no flag default", key.path),
        }
    }
}

/// The functions `#[serde(default = "...")]` names, one per defaulted key of a table that
/// also has required keys (a table whose every key has a default uses `#[serde(default)]`
/// with one `Default` impl instead). Each returns the key's declared default.
macro_rules! defaults {
    ($($f:ident: $t:ty = $key:expr;)*) => {
        $(pub(in crate::problem) fn $f() -> $t {
            <$t as $crate::problem::keys::FromDefault>::from_default(&$key)
        })*
    };
}
pub(super) use defaults;

/// Every table of keys in file order, with its heading in the reference.
pub const TABLES: &[(&str, &[&Key])] = &[
    ("[vehicle]", vehicle::ALL),
    ("[water]", water::ALL),
    ("[tow]", tow::ALL),
    ("[elevators]", elevators::ALL),
    ("[fins]", fins::ALL),
    ("[controller]", controller::ALL),
    ("[actuator]", actuator::ALL),
    ("[placement]", placement::ALL),
    ("[[envelope]]", envelope::ALL),
    ("[[point]]", point::ALL),
    ("[simulation]", simulation::ALL),
    ("[tuning]", tuning::ALL),
    ("[cable]", cable::ALL),
    ("[[sea_state]]", sea_state::ALL),
    ("[requirements]", requirements::ALL),
    ("[[scenario]]", scenario::ALL),
    ("[[scenario.disturbances]]", disturbances::ALL),
    ("[scenario.heave]", heave::ALL),
    ("[[scenario.roll_moments]]", roll_moments::ALL),
    ("[[scenario.yaw_moments]]", yaw_moments::ALL),
    ("[[scenario.side_forces]]", side_forces::ALL),
];
