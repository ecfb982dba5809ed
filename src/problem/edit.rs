//! Edits of problem-file text that keep the user's comments and layout (toml_edit).

/// The problem-file text with `[controller]` gains replaced by K_p, K_d, K_i. The result is
/// parsed and validated again before it is returned — as a file in directory `base`, where it
/// will be written, so that relative foil-table paths are checked from there — so it is always
/// a valid problem file.
pub fn with_gains(
    text: &str,
    kp: f64,
    kd: f64,
    ki: f64,
    base: Option<&std::path::Path>,
) -> Result<String, String> {
    let mut doc: toml_edit::DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| e.to_string())?;
    let controller = doc
        .get_mut("controller")
        .and_then(|c| c.as_table_like_mut())
        .ok_or("the file has no [controller] table")?;
    for (key, v) in [("kp", kp), ("kd", kd), ("ki", ki)] {
        let old = controller
            .get_mut(key)
            .ok_or_else(|| format!("[controller] has no `{key}`"))?;
        let decor = old.as_value().map(|v| v.decor().clone());
        let mut value = toml_edit::Value::from(v);
        if let Some(d) = decor {
            *value.decor_mut() = d;
        }
        *old = toml_edit::Item::Value(value);
    }
    let out = doc.to_string();
    super::parse_at(&out, "edited problem", base).map_err(|e| e.to_string())?;
    Ok(out)
}

/// The problem-file text with each `(table, key, value)` set: replaced keeping its comment
/// and layout, added (with its table) when absent, removed when the value is `None` (the key's
/// default then applies). Parsed and validated again as a file in `base`, like [`with_gains`].
pub fn with_values(
    text: &str,
    edits: &[(&str, &str, Option<f64>)],
    base: Option<&std::path::Path>,
) -> Result<String, String> {
    let mut doc: toml_edit::DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| e.to_string())?;
    for &(table, key, v) in edits {
        if !doc.contains_key(table) {
            if v.is_none() {
                continue;
            }
            doc.insert(table, toml_edit::Item::Table(toml_edit::Table::new()));
        }
        let t = doc[table]
            .as_table_like_mut()
            .ok_or_else(|| format!("`{table}` is not a table"))?;
        match (t.get_mut(key), v) {
            (Some(old), Some(v)) => {
                let decor = old.as_value().map(|v| v.decor().clone());
                let mut value = toml_edit::Value::from(v);
                if let Some(d) = decor {
                    *value.decor_mut() = d;
                }
                *old = toml_edit::Item::Value(value);
            }
            (None, Some(v)) => {
                t.insert(key, toml_edit::value(v));
            }
            (Some(_), None) => {
                t.remove(key);
            }
            (None, None) => {}
        }
    }
    let out = doc.to_string();
    super::parse_at(&out, "edited problem", base).map_err(|e| e.to_string())?;
    Ok(out)
}
