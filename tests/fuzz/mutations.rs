//! The mutation generator of `tests/fuzz_problems.rs`: a seeded PRNG, a line-level view of
//! a problem file, and the mutation classes, each marked with whether the validator must
//! reject every file it makes.

pub use crate::common::rng::SplitMix64 as Rng;

/// One line of a base file as the mutations see it.
#[derive(Debug, Clone)]
pub enum Line {
    /// `[table]` or `[[array]]`.
    Header,
    /// `key = value # comment`: the table it is in, the key, and the value's byte span.
    Key {
        table: String,
        key: String,
        value: (usize, usize),
    },
    Other,
}

/// The value part of `key = value  # comment` (byte span in `line`), comments outside quotes.
pub fn value_span(line: &str) -> Option<(usize, usize)> {
    let eq = line.find('=')?;
    let mut quoted = false;
    let mut end = line.len();
    for (i, ch) in line.char_indices().skip_while(|&(i, _)| i <= eq) {
        match ch {
            '"' => quoted = !quoted,
            '#' if !quoted => {
                end = i;
                break;
            }
            _ => {}
        }
    }
    let raw = &line[eq + 1..end];
    let start = eq + 1 + (raw.len() - raw.trim_start().len());
    Some((start, eq + 1 + raw.trim_end().len()))
}

pub fn analyse(text: &str) -> Vec<Line> {
    let mut table = String::new();
    text.lines()
        .map(|l| {
            let t = l.trim_start();
            if t.starts_with('[') {
                table = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
                Line::Header
            } else if t.starts_with(|c: char| c.is_ascii_alphabetic()) && t.contains('=') {
                Line::Key {
                    table: table.clone(),
                    key: t[..t.find('=').unwrap()].trim().to_string(),
                    value: value_span(l).unwrap(),
                }
            } else {
                Line::Other
            }
        })
        .collect()
}

/// Keys without a default: deleting one must be rejected.
pub const REQUIRED: &[(&str, &[&str])] = &[
    ("", &["name"]),
    (
        "vehicle",
        &[
            "mass_kg",
            "inertia_pitch_kgm2",
            "added_mass_surge_kg",
            "added_mass_heave_kg",
            "added_mass_pitch_kgm2",
            "damping_surge_kgps",
            "damping_heave_kgps",
            "damping_pitch_kgm2ps",
            "quad_damping_surge_kgpm",
            "quad_damping_heave_kgpm",
            "quad_damping_pitch_kgm2",
            "weight_n",
            "buoyancy_n",
        ],
    ),
    (
        "tow",
        &[
            "speed_mps",
            "force_forward_n",
            "force_up_n",
            "point_height_m",
        ],
    ),
    (
        "elevators",
        &[
            "area_m2",
            "lift_slope_per_deg",
            "drag_slope_per_deg",
            "max_deflection_deg",
            "lever_arm_m",
        ],
    ),
    ("controller", &["kp", "kd", "ki"]),
    ("placement", &["point_x_range_m", "cg_x_range_m"]),
    ("envelope", &["name"]),
    ("point", &["name", "point_x_m", "cg_x_m"]),
    ("scenario", &["name"]),
    ("tuning", &["kp_range", "kd_range", "ki_range"]),
    ("tuning.actuator", &["name"]),
];

pub const RANGE_KEYS: &[&str] = &[
    "point_x_range_m",
    "cg_x_range_m",
    "point_height_range_m",
    "cg_z_range_m",
    "kp_range",
    "kd_range",
    "ki_range",
];

pub fn required(table: &str, key: &str) -> bool {
    REQUIRED
        .iter()
        .any(|(t, keys)| *t == table && keys.contains(&key))
}

/// A mutation class: its name, whether the validator must reject every file it makes, and
/// how it edits the file.
pub struct Class {
    pub name: &'static str,
    pub must_reject: bool,
    edit: Edit,
}

pub enum Edit {
    /// Replace one number of a value with one of these.
    Number(&'static [&'static str]),
    /// Any other edit (`None` when the file has nothing it applies to).
    Lines(fn(&mut Rng, &str, &[Line]) -> Option<String>),
}

impl Class {
    pub fn apply(&self, rng: &mut Rng, text: &str, lines: &[Line]) -> Option<String> {
        match self.edit {
            Edit::Number(values) => replace_number(rng, text, lines, values),
            Edit::Lines(f) => f(rng, text, lines),
        }
    }
}

/// The byte spans of the numbers in a value (outside strings).
pub fn numbers(value: &str) -> Vec<(usize, usize)> {
    let b = value.as_bytes();
    let (mut out, mut i, mut quoted) = (Vec::new(), 0, false);
    while i < b.len() {
        let c = b[i];
        let boundary = i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b"_.".contains(&b[i - 1]));
        if c == b'"' {
            quoted = !quoted;
            i += 1;
        } else if !quoted && boundary && (c.is_ascii_digit() || c == b'-' || c == b'+') {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b"._+-".contains(&b[i])) {
                i += 1;
            }
            if b[start..i].iter().any(u8::is_ascii_digit) {
                out.push((start, i));
            }
        } else {
            i += 1;
        }
    }
    out
}

/// Join lines back into a file, with line `at` replaced by `with` (`None`: deleted).
pub fn splice(text: &str, at: usize, with: Option<String>) -> String {
    let mut out = String::with_capacity(text.len() + 64);
    for (i, l) in text.lines().enumerate() {
        let line = if i == at { with.as_deref() } else { Some(l) };
        if let Some(l) = line {
            out.push_str(l);
            out.push('\n');
        }
    }
    out
}

/// Pick a key line satisfying `ok`; returns its index, line text and value span.
pub fn key_line<'a>(
    rng: &mut Rng,
    text: &'a str,
    lines: &[Line],
    ok: impl Fn(&str, &str, &str) -> bool,
) -> Option<(usize, &'a str, (usize, usize))> {
    let all: Vec<&str> = text.lines().collect();
    let hits: Vec<(usize, (usize, usize))> = lines
        .iter()
        .enumerate()
        .filter_map(|(i, l)| match l {
            Line::Key { table, key, value } if ok(table, key, &all[i][value.0..value.1]) => {
                Some((i, *value))
            }
            _ => None,
        })
        .collect();
    if hits.is_empty() {
        return None;
    }
    let &(i, v) = rng.pick(&hits);
    Some((i, all[i], v))
}

/// Replace one number token of a value with one of `values`.
pub fn replace_number(
    rng: &mut Rng,
    text: &str,
    lines: &[Line],
    values: &[&str],
) -> Option<String> {
    let (i, line, (s, e)) = key_line(rng, text, lines, |_, _, v| !numbers(v).is_empty())?;
    let spans = numbers(&line[s..e]);
    let &(a, b) = rng.pick(&spans);
    let new = format!("{}{}{}", &line[..s + a], rng.pick(values), &line[s + b..]);
    Some(splice(text, i, Some(new)))
}

/// The kind of a TOML value by its first character.
pub fn kind(value: &str) -> char {
    match value.chars().next() {
        Some('"') => 's',
        Some('[') => 'a',
        Some('{') => 't',
        Some('t' | 'f') => 'b',
        _ => 'n',
    }
}

pub const CLASSES: &[Class] = &[
    Class {
        name: "delete a required key",
        must_reject: true,
        edit: Edit::Lines(|rng, text, lines| {
            let (i, ..) = key_line(rng, text, lines, |t, k, _| required(t, k))?;
            Some(splice(text, i, None))
        }),
    },
    Class {
        name: "delete any line",
        must_reject: false,
        edit: Edit::Lines(|rng, text, _| {
            let at = rng.below(text.lines().count());
            Some(splice(text, at, None))
        }),
    },
    Class {
        name: "duplicate a key or header line",
        must_reject: true,
        edit: Edit::Lines(|rng, text, lines| {
            let at: Vec<usize> = (0..lines.len())
                .filter(|&i| !matches!(lines[i], Line::Other))
                .collect();
            let i = *rng.pick(&at);
            let l = text.lines().nth(i)?;
            Some(splice(text, i, Some(format!("{l}\n{l}"))))
        }),
    },
    Class {
        name: "number -> +-1e300, +-1e308",
        must_reject: true,
        edit: Edit::Number(&["1e300", "-1e300", "1e308", "-1e308"]),
    },
    Class {
        name: "number -> nan, inf",
        must_reject: true,
        edit: Edit::Number(&["nan", "-nan", "inf", "-inf", "+inf"]),
    },
    Class {
        name: "number -> integer beyond i64",
        must_reject: true,
        edit: Edit::Number(&["99999999999999999999", "-99999999999999999999"]),
    },
    Class {
        name: "number -> 1e-300, 0, -0, 5e-324",
        must_reject: false,
        edit: Edit::Number(&["1e-300", "-1e-300", "0", "-0", "0.0", "-0.0", "5e-324"]),
    },
    Class {
        name: "number -> huge integer",
        must_reject: false,
        edit: Edit::Number(&["99999999999", "-99999999999", "9223372036854775807"]),
    },
    Class {
        name: "number -> large but plausible",
        must_reject: false,
        edit: Edit::Number(&["100", "-100", "50", "1e4", "1e7", "1e8", "-1e8", "1e12"]),
    },
    Class {
        name: "value -> another type",
        must_reject: true,
        edit: Edit::Lines(|rng, text, lines| {
            // `requirements.pitch_rms_deg` takes a number or a table of them: either is valid.
            let (i, line, (s, e)) = key_line(rng, text, lines, |_, k, _| k != "pitch_rms_deg")?;
            let others: Vec<&str> = ["1.5", "\"oops\"", "[1.0, 2.0]", "{ x = 1.0 }", "true"]
                .into_iter()
                .filter(|r| kind(r) != kind(&line[s..e]))
                .collect();
            let new = format!("{}{}{}", &line[..s], rng.pick(&others), &line[e..]);
            Some(splice(text, i, Some(new)))
        }),
    },
    Class {
        name: "[lo, hi] with an element more or less",
        must_reject: true,
        edit: Edit::Lines(|rng, text, lines| {
            let (i, line, (s, e)) = key_line(rng, text, lines, |_, k, _| RANGE_KEYS.contains(&k))?;
            let inner = line[s + 1..e - 1].to_string();
            let new = if rng.below(2) == 0 {
                format!("[{inner}, 0.5]")
            } else {
                format!("[{}]", inner.split(',').next().unwrap())
            };
            Some(splice(
                text,
                i,
                Some(format!("{}{new}{}", &line[..s], &line[e..])),
            ))
        }),
    },
    Class {
        name: "unknown key",
        must_reject: true,
        edit: Edit::Lines(|rng, text, lines| {
            let mut at: Vec<usize> = (0..lines.len())
                .filter(|&i| matches!(lines[i], Line::Header))
                .collect();
            at.push(usize::MAX); // the top level, before everything
            let i = *rng.pick(&at);
            let bogus = "bogus_key_m = 1.0";
            Some(match text.lines().nth(i) {
                Some(l) => splice(text, i, Some(format!("{l}\n{bogus}"))),
                None => format!("{bogus}\n{text}"),
            })
        }),
    },
    Class {
        name: "truncate at a random byte",
        must_reject: false,
        edit: Edit::Lines(|rng, text, _| {
            let mut cut = rng.below(text.len());
            while !text.is_char_boundary(cut) {
                cut -= 1;
            }
            Some(text[..cut].to_string())
        }),
    },
    Class {
        name: "garbage bytes",
        must_reject: false,
        edit: Edit::Lines(|rng, text, _| {
            let mut bytes = text.as_bytes().to_vec();
            let at = rng.below(bytes.len());
            let junk: Vec<u8> = (0..1 + rng.below(8))
                .map(|_| rng.next_u64() as u8)
                .collect();
            bytes.splice(at..at, junk);
            Some(String::from_utf8_lossy(&bytes).into_owned())
        }),
    },
];
