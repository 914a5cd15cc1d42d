//! `Tyre.shape` and its result, `tyre.Shape`: the deformed sidewall surface of one steady state
//! as mesh arrays ([`tyre::mesh`]), with the `.vtu` and `.glb` writers of `tyre shape`
//! ([`tyre_output::export`]).

use std::path::PathBuf;

use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use tyre::mesh::{self, SurfaceMesh};
use tyre::steady;
use tyre::Sidewall;
use tyre_output::export::{self, Format};
use tyre_output::file::{check_output_path, OutputFile};

use crate::errors;
use crate::steady::SteadyArgs;
use crate::tyre_class::PyTyre;

/// Displacement scale of `Tyre.shape` by default, the one of `tyre shape`.
pub const DEFAULT_SCALE: f64 = 5.0;

/// Mesh `(n_phi, n_psi)` of `Tyre.shape` by default, the one of `tyre shape`.
pub const DEFAULT_RESOLUTION: (usize, usize) = (360, 41);

/// The deformed sidewall of a steady state: points in metres, origin on the ground under the
/// wheel centre, x forward, y along the axle, z up; displacements multiplied by `scale`.
#[pyclass(name = "Shape", module = "tyre", frozen)]
pub struct PyShape {
    mesh: SurfaceMesh,
}

/// Meshes the steady state of `args` on `tyre`.
pub fn shape(
    py: Python<'_>,
    tyre: &PyTyre,
    args: &SteadyArgs<'_>,
    scale: f64,
    resolution: (usize, usize),
) -> PyResult<PyShape> {
    let (n_phi, n_psi) = resolution;
    mesh::check_mesh_inputs(n_phi, n_psi, scale).map_err(errors::mesh)?;
    let inputs = args.inputs(tyre)?;
    let geometry = *tyre.tyre.geometry();
    let reading = tyre.reading;
    let mesh = py.detach(|| {
        let state =
            steady::solve(&inputs.rolling, &inputs.point, inputs.method).map_err(errors::steady)?;
        let sidewall = Sidewall::new(&geometry, reading);
        mesh::deformed_sidewall(&geometry, &sidewall, &state, n_phi, n_psi, scale)
            .map_err(errors::mesh)
    })?;
    Ok(PyShape { mesh })
}

fn points<'py>(py: Python<'py>, p: &[[f64; 3]]) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let rows: Vec<Vec<f64>> = p.iter().map(|x| x.to_vec()).collect();
    Ok(PyArray2::from_vec2(py, &rows)?)
}

#[pymethods]
impl PyShape {
    /// Points of the deformed surface, m, shape `(n_phi·n_psi, 3)`.
    #[getter]
    fn positions<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points(py, &self.mesh.positions)
    }
    /// Points of the undeformed surface, m, shape `(n_phi·n_psi, 3)`.
    #[getter]
    fn undeformed<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        points(py, &self.mesh.undeformed)
    }
    /// True-scale displacement magnitude of each point, m.
    #[getter]
    fn displacement_magnitude<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.mesh.displacement_magnitude)
    }
    /// Whether each point lies on the contact arc of the tread.
    #[getter]
    fn in_contact<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        PyArray1::from_slice(py, &self.mesh.in_contact)
    }
    /// Triangles as point indices, shape `(m, 3)`, dtype uint32.
    #[getter]
    fn triangles<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<u32>>> {
        let rows: Vec<Vec<u32>> = self.mesh.triangles.iter().map(|t| t.to_vec()).collect();
        Ok(PyArray2::from_vec2(py, &rows)?)
    }
    /// Circumferential angle α of each column, rad.
    #[getter]
    fn alpha<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.mesh.alpha)
    }
    /// Meridian angle ψ of each row, rad.
    #[getter]
    fn psi<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.mesh.psi)
    }
    /// `(n_phi, n_psi)`: columns around the circumference, rows across the sidewall.
    #[getter]
    fn resolution(&self) -> (usize, usize) {
        (self.mesh.n_phi, self.mesh.n_psi)
    }
    /// The displacement scale of `positions`.
    #[getter]
    fn scale(&self) -> f64 {
        self.mesh.scale
    }
    /// Height of the wheel centre above the ground, m.
    #[getter]
    fn centre_height(&self) -> f64 {
        self.mesh.centre_height
    }

    /// Writes the surface to `path`: VTK XML unstructured grid (`.vtu`, ParaView) or binary
    /// glTF 2.0 (`.glb`) by the extension; the file appears complete or not at all.
    fn write(&self, py: Python<'_>, path: PathBuf) -> PyResult<()> {
        check_output_path("path", &path, &["vtu", "glb"]).map_err(PyValueError::new_err)?;
        let format = Format::from_path(&path).map_err(PyValueError::new_err)?;
        let file = OutputFile::create(&path).map_err(PyOSError::new_err)?;
        py.detach(|| export::write(&self.mesh, format, file))
            .map_err(|e| PyOSError::new_err(format!("{e:#}")))
    }

    fn __repr__(&self) -> String {
        format!(
            "Shape({} points, {} triangles, scale={})",
            self.mesh.positions.len(),
            self.mesh.triangles.len(),
            tyre::fmt_num(self.mesh.scale)
        )
    }
}
