//! A table as a list of columns, each its header and how a row writes its cell: every table of
//! the report and the CLI is built from one, so no row can have a cell more or less than the
//! header.

/// One column of a table of rows `R`: its header ("u [m/s]": a unit goes in trailing
/// brackets) and its cell for a row.
pub struct Column<'a, R> {
    head: String,
    cell: Box<dyn Fn(&R) -> String + 'a>,
}

impl<'a, R> Column<'a, R> {
    pub fn new(head: impl Into<String>, cell: impl Fn(&R) -> String + 'a) -> Self {
        Self {
            head: head.into(),
            cell: Box::new(cell),
        }
    }

    /// `N` columns under `heads` whose cells of a row come together, the `N` of `cells(row)`.
    pub fn group<const N: usize>(
        heads: [&str; N],
        cells: impl Fn(&R) -> [String; N] + Clone + 'a,
    ) -> [Self; N] {
        std::array::from_fn(|i| {
            let cells = cells.clone();
            Column::new(heads[i], move |r: &R| std::mem::take(&mut cells(r)[i]))
        })
    }
}

/// The columns of a table of rows `R`, in order.
pub struct Columns<'a, R>(Vec<Column<'a, R>>);

impl<'a, R> Default for Columns<'a, R> {
    fn default() -> Self {
        Self(Vec::new())
    }
}

impl<'a, R> Columns<'a, R> {
    pub fn new() -> Self {
        Self::default()
    }

    /// These columns and then `head`, whose cell of a row is `cell`.
    pub fn col(self, head: impl Into<String>, cell: impl Fn(&R) -> String + 'a) -> Self {
        self.cols([Column::new(head, cell)])
    }

    /// [`Columns::col`] when `when`, else these columns unchanged.
    pub fn col_if(
        self,
        when: bool,
        head: impl Into<String>,
        cell: impl Fn(&R) -> String + 'a,
    ) -> Self {
        if when { self.col(head, cell) } else { self }
    }

    /// These columns and then `more`.
    pub fn cols(mut self, more: impl IntoIterator<Item = Column<'a, R>>) -> Self {
        self.0.extend(more);
        self
    }

    /// The table of `rows`, one row each, in order.
    pub fn table(&self, rows: impl IntoIterator<Item = R>) -> TableData {
        TableData {
            header: self.0.iter().map(|c| c.head.clone()).collect(),
            rows: rows
                .into_iter()
                .map(|r| self.0.iter().map(|c| (c.cell)(&r)).collect())
                .collect(),
        }
    }
}

/// A header and rows of cells, one cell per header column in every row: only
/// [`Columns::table`] makes one.
#[derive(Debug, Clone, PartialEq)]
pub struct TableData {
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl TableData {
    pub fn header(&self) -> &[String] {
        &self.header
    }

    pub fn rows(&self) -> &[Vec<String>] {
        &self.rows
    }
}
