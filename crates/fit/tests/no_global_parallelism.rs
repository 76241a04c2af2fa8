//! faer's global parallelism is disabled in this test binary (faer panics when code reads the
//! disabled global): least squares, SVD and constrained fits pass `Par::Seq` explicitly, so they
//! still run (STYLE.md §5).

use ahv_fit::{
    ConstrainedOptions, Constraint, ConstraintKind, Design, FitOptions, constrained_least_squares,
    least_squares,
};

#[test]
fn fits_never_read_the_global_parallelism() {
    faer::disable_global_parallelism();
    let m = 64;
    let data: Vec<f64> = (0..m)
        .flat_map(|i| {
            let x = i as f64 / m as f64;
            [1.0, x, x * x, x]
        })
        .collect();
    // Column 3 repeats column 1: the rank-deficient (SVD) path runs too.
    let a = Design::new(m, 4, data).unwrap();
    let b: Vec<f64> = (0..m).map(|i| (i as f64).sin()).collect();
    let f = least_squares(
        &a,
        &b,
        &FitOptions {
            folds: 4,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(f.rank, 3);
    let c = constrained_least_squares(
        &a,
        &b,
        &ConstrainedOptions {
            constraints: vec![Constraint::coefficient(4, 0, ConstraintKind::Le, -10.0)],
            ..Default::default()
        },
    )
    .unwrap();
    assert!(c.coefficients.is_some());
}
