//! The anchors of a report's headings, as GitHub makes them for the Markdown, so that the HTML's
//! ids and every table of contents link to the same names in both renderings.

use std::collections::HashMap;

use super::document::{Block, Document};

/// GitHub's anchor of a heading: lower case; letters, digits, `-` and `_` kept (any script:
/// "φ" stays); each space becomes `-`; everything else dropped — among it the backticks and
/// asterisks of `code` and **bold**, so inline markup never reaches an anchor. "Roll (6-DOF)"
/// gives "roll-6-dof". (GitHub also drops the underscores of _emphasis_; the reports use none.)
pub fn slug(text: &str) -> String {
    text.chars()
        .filter(|c| !matches!(c, '`' | '*'))
        .flat_map(char::to_lowercase)
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors given so far, making each new one unique by GitHub's rule: a slug already taken
/// gets "-1", "-2", … (the first of those not taken either), counted per slug in document order.
#[derive(Default)]
struct Slugs {
    /// Each anchor given, with how many times its slug has been repeated.
    taken: HashMap<String, usize>,
}

impl Slugs {
    fn unique(&mut self, text: &str) -> String {
        let base = slug(text);
        let mut id = base.clone();
        while self.taken.contains_key(&id) {
            let n = self.taken.entry(base.clone()).or_default();
            *n += 1;
            id = format!("{base}-{n}");
        }
        self.taken.insert(id.clone(), 0);
        id
    }
}

/// One heading of a document.
pub(super) struct Entry<'a> {
    pub text: &'a str,
    pub id: String,
    /// Listed by the tables of contents before it: a level-1 heading outside every box.
    pub listed: bool,
}

/// Every heading's anchor and what each table of contents lists, from one walk of a document
/// in reading order (the title first, then the blocks, into boxes), for both renderers.
pub(super) struct Outline<'a> {
    pub title_id: String,
    /// The headings after the title, in reading order.
    pub headings: Vec<Entry<'a>>,
    /// For each `Block::Contents` in reading order, how many headings come before it.
    contents_at: Vec<usize>,
}

impl<'a> Outline<'a> {
    pub fn of(doc: &'a Document) -> Self {
        let mut slugs = Slugs::default();
        let mut outline = Outline {
            title_id: slugs.unique(&doc.title),
            headings: Vec::new(),
            contents_at: Vec::new(),
        };
        outline.walk(&doc.blocks, false, &mut slugs);
        outline
    }

    fn walk(&mut self, blocks: &'a [Block], boxed: bool, slugs: &mut Slugs) {
        for b in blocks {
            match b {
                Block::Heading { level, text } => self.headings.push(Entry {
                    text,
                    id: slugs.unique(text),
                    listed: *level == 1 && !boxed,
                }),
                Block::Contents => self.contents_at.push(self.headings.len()),
                Block::Boxed(inner) => self.walk(inner, true, slugs),
                _ => {}
            }
        }
    }
}

/// Where a renderer is in its walk of the blocks: the next heading, table of contents and
/// figure number, so both renderings number and name them alike.
pub(super) struct Cursor<'o, 'a> {
    outline: &'o Outline<'a>,
    heading: usize,
    contents: usize,
    figure: usize,
}

impl<'o, 'a> Cursor<'o, 'a> {
    pub fn new(outline: &'o Outline<'a>) -> Self {
        Cursor {
            outline,
            heading: 0,
            contents: 0,
            figure: 0,
        }
    }

    /// The anchor of the heading being rendered.
    pub fn heading_id(&mut self) -> &'o str {
        self.heading += 1;
        &self.outline.headings[self.heading - 1].id
    }

    /// What the table of contents being rendered lists.
    pub fn contents(&mut self) -> impl Iterator<Item = &'o Entry<'a>> + use<'o, 'a> {
        self.contents += 1;
        let from = self.outline.contents_at[self.contents - 1];
        self.outline.headings[from..].iter().filter(|e| e.listed)
    }

    /// The number of the figure being rendered, from 1.
    pub fn figure(&mut self) -> usize {
        self.figure += 1;
        self.figure
    }
}
