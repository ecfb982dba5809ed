//! `report::columns`: a table built from a column list has one cell per header in every row,
//! conditional columns come and go whole, and grouped columns split one computation.

use towfish_opt::report::tables::{Column, Columns};

#[test]
fn every_row_has_one_cell_per_column_in_column_order() {
    let rows = [(1.5, "nominal"), (2.0, "fast")];
    for extra in [false, true] {
        let t = Columns::<&(f64, &str)>::new()
            .col("condition", |r| r.1.to_string())
            .col_if(extra, "u [m/s]", |r| format!("{:.2}", r.0))
            .col("twice [m/s]", |r| format!("{:.1}", 2.0 * r.0))
            .table(&rows);
        let want_header: &[&str] = if extra {
            &["condition", "u [m/s]", "twice [m/s]"]
        } else {
            &["condition", "twice [m/s]"]
        };
        assert_eq!(t.header(), want_header);
        assert_eq!(t.rows().len(), 2);
        let last = if extra {
            vec!["fast", "2.00", "4.0"]
        } else {
            vec!["fast", "4.0"]
        };
        assert_eq!(t.rows()[1], last);
        assert!(t.rows().iter().all(|r| r.len() == t.header().len()));
    }
}

#[test]
fn a_group_of_columns_shares_one_cells_call_per_column() {
    let t = Columns::<i32>::new()
        .col("n", |n| n.to_string())
        .cols(Column::group(["n²", "n³"], |n: &i32| {
            [(n * n).to_string(), (n * n * n).to_string()]
        }))
        .table([2, -3]);
    assert_eq!(t.header(), ["n", "n²", "n³"]);
    assert_eq!(t.rows(), [vec!["2", "4", "8"], vec!["-3", "9", "-27"]]);
}
