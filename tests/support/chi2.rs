//! The χ² verdict every sampler test asserts: the test passed, and the pdf integrates to one
//! over the domain within 10⁻³ (`CHI2_VERBOSE=1` prints each outcome). A test whose report
//! carries no integral (tabulated densities checked against `f/∫f`) asserts the first half,
//! [`assert_chi2_verdict`].
#![allow(dead_code)] // each test file uses one or both

use vzorek::chi2::Chi2Report;

/// Panics with the failure's reason unless `report` passed.
pub fn assert_chi2_verdict(report: &Chi2Report, what: &str) {
    if std::env::var_os("CHI2_VERBOSE").is_some() {
        eprintln!(
            "{what}: {:?}, ∫pdf = {}",
            report.outcome, report.pdf_integral
        );
    }
    assert!(
        report.passed(),
        "{what}: {}",
        report.verdict.as_ref().unwrap_err()
    );
}

/// Panics with the failure's reason unless `report` passed and its `∫pdf` is within 10⁻³ of 1.
pub fn assert_chi2_passes(report: &Chi2Report, what: &str) {
    assert_chi2_verdict(report, what);
    assert!(
        (report.pdf_integral - 1.0).abs() <= 1e-3,
        "{what}: ∫pdf = {}",
        report.pdf_integral
    );
}
