//! A small SVG reader for the figure tests: the start tags of a figure in document order, with
//! their attributes, a `<text>`'s content (entities as written) and whether the element sits
//! inside a `<g class="legend…">`. Enough for plotters' output and the figures' own elements.
#![allow(dead_code)]

/// One start tag.
#[derive(Debug, Clone)]
pub struct Element {
    pub tag: String,
    pub attrs: Vec<(String, String)>,
    /// The content of a `<text>`, trimmed ("" for other tags).
    pub text: String,
    /// Inside a `<g>` whose class mentions "legend".
    pub in_legend_group: bool,
}

impl Element {
    pub fn get(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }

    /// A numeric attribute, when present and a number.
    pub fn num(&self, key: &str) -> Option<f64> {
        self.get(key).and_then(|v| v.trim().parse().ok())
    }

    /// A numeric attribute the element must have (panics naming it otherwise).
    pub fn value(&self, key: &str) -> f64 {
        let v = self
            .get(key)
            .unwrap_or_else(|| panic!("{} lacks {key}", self.tag));
        v.trim()
            .parse()
            .unwrap_or_else(|e| panic!("{} {key} = {v:?}: {e}", self.tag))
    }

    pub fn classes(&self) -> Vec<&str> {
        self.get("class")
            .map(|c| c.split_whitespace().collect())
            .unwrap_or_default()
    }

    pub fn has_class(&self, class: &str) -> bool {
        self.classes().contains(&class)
    }
}

/// Every start tag of `svg`, in document order.
pub fn elements(svg: &str) -> Vec<Element> {
    let mut out = Vec::new();
    let mut legend_depth: Vec<bool> = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find('<') {
        rest = &rest[start + 1..];
        let end = rest.find('>').expect("tag ends");
        let tag = &rest[..end];
        rest = &rest[end + 1..];
        if let Some(closing) = tag.strip_prefix('/') {
            if closing.trim() == "g" {
                legend_depth.pop();
            }
            continue;
        }
        if tag.starts_with('!') || tag.starts_with('?') {
            continue;
        }
        let self_closing = tag.ends_with('/');
        let tag = tag.trim_end_matches('/');
        let (name, mut a) = tag.split_once(char::is_whitespace).unwrap_or((tag, ""));
        let mut attrs = Vec::new();
        while let Some(eq) = a.find("=\"") {
            let key = a[..eq].trim().to_string();
            let after = &a[eq + 2..];
            let close = after.find('"').expect("attribute value ends");
            attrs.push((key, after[..close].to_string()));
            a = &after[close + 1..];
        }
        let text = if name == "text" {
            rest[..rest.find("</text>").expect("text ends")]
                .trim()
                .to_string()
        } else {
            String::new()
        };
        let el = Element {
            tag: name.to_string(),
            attrs,
            text,
            in_legend_group: legend_depth.iter().any(|&l| l),
        };
        if el.tag == "g" && !self_closing {
            legend_depth.push(el.get("class").is_some_and(|c| c.contains("legend")));
        }
        out.push(el);
    }
    out
}
