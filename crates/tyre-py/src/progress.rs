//! Progress bars (tqdm, when installed) for long computations.

use pyo3::prelude::*;

/// A progress bar: a tqdm bar, or nothing (`tyre._progress.bar` decides from `enabled`:
/// `True`, `False`, or `None` for "tqdm when installed and the work is long"). Closed on drop.
pub struct Progress {
    bar: Option<Py<PyAny>>,
}

impl Progress {
    /// A bar of `total` units labelled `desc`.
    pub fn new(
        py: Python<'_>,
        total: usize,
        desc: &str,
        enabled: Option<bool>,
        long: bool,
    ) -> PyResult<Self> {
        let bar = py
            .import("tyre._progress")?
            .getattr("bar")?
            .call1((total, desc, enabled, long))?;
        Ok(Self {
            bar: (!bar.is_none()).then(|| bar.unbind()),
        })
    }

    /// Advances the bar by `n` units.
    pub fn update(&self, py: Python<'_>, n: usize) -> PyResult<()> {
        if let Some(b) = &self.bar {
            b.bind(py).call_method1("update", (n,))?;
        }
        Ok(())
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        if let Some(b) = self.bar.take() {
            Python::attach(|py| {
                let _ = b.bind(py).call_method0("close");
            });
        }
    }
}
