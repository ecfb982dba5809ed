/// Why a figure could not be drawn. Drawing into a string cannot fail for I/O reasons; these
/// are bad inputs, or plotters refusing a layout.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Nothing to draw: no series, or only empty ones.
    #[error("figure `{figure}` has no data to draw")]
    NoData { figure: String },
    /// A data point is NaN or infinite.
    #[error("series `{series}` has a non-finite value at index {index}")]
    NonFinite { series: String, index: usize },
    /// A log-scale axis got a value ≤ 0.
    #[error("series `{series}` has a value ≤ 0 at index {index}, not drawable on a log axis")]
    NonPositive { series: String, index: usize },
    /// plotters reported an error (layout or backend).
    #[error("plotters: {0}")]
    Draw(String),
}

impl FigureError {
    pub(crate) fn draw<E: std::fmt::Display>(e: E) -> Self {
        FigureError::Draw(e.to_string())
    }
}
