//! VTK XML unstructured grid (`.vtu`) via `vtkio`.
//!
//! Contents: the deformed points at the mesh's scale (m, ground frame of [`tyre::mesh`]: z up,
//! ground z = 0, origin under the wheel centre), one triangle cell per mesh triangle (wound
//! outward), and point data
//! * `displacement_magnitude` (scalar, m, true scale),
//! * `in_contact` (scalar, UInt8, 1 where the point's column is in the contact arc),
//! * `displacement` (vector, m, true scale: deformed − undeformed),
//! * `undeformed` (vector, m: the undeformed positions in the same frame).
//!
//! In ParaView, "Warp By Vector" with `displacement` on a copy whose points are set from
//! `undeformed` gives any other scale; the undeformed tyre is `undeformed` itself.

use std::io::Write;

use tyre::mesh::SurfaceMesh;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, IOBuffer, UnstructuredGridPiece,
    Version, VertexNumbers, Vtk,
};

/// Names of the point-data arrays.
pub const DISPLACEMENT_MAGNITUDE: &str = "displacement_magnitude";
/// See the module docs.
pub const IN_CONTACT: &str = "in_contact";
/// See the module docs.
pub const DISPLACEMENT: &str = "displacement";
/// See the module docs.
pub const UNDEFORMED: &str = "undeformed";

/// The VTK model of `mesh`.
pub fn model(mesh: &SurfaceMesh) -> Vtk {
    let flat = |points: &[[f64; 3]]| points.iter().flatten().copied().collect::<Vec<f64>>();
    let displacement: Vec<f64> = mesh
        .positions
        .iter()
        .zip(&mesh.undeformed)
        .flat_map(|(p, q)| (0..3).map(move |c| (p[c] - q[c]) / mesh.scale))
        .collect();
    let connectivity: Vec<u64> = mesh.triangles.iter().flatten().map(|&k| k.into()).collect();
    let offsets: Vec<u64> = (1..=mesh.triangles.len() as u64).map(|k| 3 * k).collect();
    Vtk {
        version: Version::new_xml(1, 0),
        title: String::new(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: IOBuffer::F64(flat(&mesh.positions)),
            cells: Cells {
                cell_verts: VertexNumbers::XML {
                    connectivity,
                    offsets,
                },
                types: vec![CellType::Triangle; mesh.triangles.len()],
            },
            data: Attributes {
                point: vec![
                    Attribute::scalars(DISPLACEMENT_MAGNITUDE, 1)
                        .with_data(mesh.displacement_magnitude.clone()),
                    Attribute::scalars(IN_CONTACT, 1).with_data(
                        mesh.in_contact
                            .iter()
                            .map(|&c| u8::from(c))
                            .collect::<Vec<u8>>(),
                    ),
                    Attribute::vectors(DISPLACEMENT).with_data(displacement),
                    Attribute::vectors(UNDEFORMED).with_data(flat(&mesh.undeformed)),
                ],
                cell: vec![],
            },
        }),
    }
}

/// Writes `mesh` as VTK XML into `writer` (the format is not re-derived from a path).
pub fn write(mesh: &SurfaceMesh, writer: impl Write) -> anyhow::Result<()> {
    model(mesh)
        .write_xml(writer)
        .map_err(|e| anyhow::anyhow!("cannot encode the VTK XML: {e}"))
}
