//! End-to-end tests of `tyre shape` (the real binary, files in a temp dir): every file is read
//! back with an independent reader (vtkio's own XML parser for `.vtu`, the `gltf` crate's
//! importer and validator for `.glb`) and checked for content.

mod common;

use common::{point_array, stderr_of_failure, stdout_of, tyre, TempDir, R};
use vtkio::model::{DataSet, VertexNumbers, Vtk};

#[test]
fn vtu_reads_back_with_the_mesh_and_the_contact_on_the_ground() {
    let dir = TempDir::new();
    let path = dir.0.join("tyre.vtu");
    let out = stdout_of(
        tyre()
            .args(["shape", "--load", "300", "--slip-angle-deg", "2"])
            .args(["--scale", "1", "--resolution", "180,21", "--out"])
            .arg(&path),
    );
    assert!(out.contains("3780 points"), "{out}");
    assert!(out.contains("displacement scale: 1 "), "{out}");

    let vtk = Vtk::import(&path).expect("vtkio parses the file");
    let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
        panic!("not an unstructured grid");
    };
    assert_eq!(pieces.len(), 1);
    let piece = pieces[0].load_piece_data(None).unwrap();
    let (n_phi, n_psi) = (180, 21);
    let n = n_phi * n_psi;
    let points: Vec<f64> = piece.points.cast_into().unwrap();
    assert_eq!(points.len(), 3 * n);
    assert_eq!(piece.cells.types.len(), 2 * n_phi * (n_psi - 1));
    assert_eq!(piece.cells.cell_verts.num_cells(), 2 * n_phi * (n_psi - 1));
    if let VertexNumbers::XML { connectivity, .. } = &piece.cells.cell_verts {
        assert_eq!(connectivity.len(), 3 * piece.cells.types.len());
        assert!(connectivity.iter().all(|&k| (k as usize) < n));
    }
    assert!(piece
        .cells
        .types
        .iter()
        .all(|t| *t == vtkio::model::CellType::Triangle));

    let attrs = &piece.data.point;
    let (c, magnitude) = point_array(attrs, "displacement_magnitude");
    assert_eq!((c, magnitude.len()), (1, n));
    let (c, contact) = point_array(attrs, "in_contact");
    assert_eq!((c, contact.len()), (1, n));
    let (c, displacement) = point_array(attrs, "displacement");
    assert_eq!((c, displacement.len()), (3, 3 * n));
    let (c, undeformed) = point_array(attrs, "undeformed");
    assert_eq!((c, undeformed.len()), (3, 3 * n));

    // Ranges: the beads do not move, the largest displacement is a few mm.
    let max = magnitude.iter().copied().fold(0.0, f64::max);
    let min = magnitude.iter().copied().fold(f64::INFINITY, f64::min);
    assert!((0.0..1e-12).contains(&min), "{min}");
    assert!((1e-3..2e-2).contains(&max), "{max}");
    assert!(contact.iter().all(|&c| c == 0.0 || c == 1.0));
    let n_contact = contact.iter().filter(|&&c| c == 1.0).count();
    assert!(n_contact > 0 && n_contact % n_psi == 0 && n_contact < n / 10);
    // At scale 1: points = undeformed + displacement, |displacement| = magnitude.
    for k in 0..n {
        let d = &displacement[3 * k..3 * k + 3];
        let norm = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        assert!((norm - magnitude[k]).abs() < 1e-12);
        for c in 0..3 {
            assert!((undeformed[3 * k + c] + d[c] - points[3 * k + c]).abs() < 1e-12);
        }
    }

    // The contact arc is at the bottom: the lowest point of the mesh is in it, the tread-line
    // points in it (row n_psi / 2) are on the ground z = 0, and they are below every tread-line
    // point outside it.
    let z = |k: usize| points[3 * k + 2];
    let lowest = (0..n).min_by(|&a, &b| z(a).total_cmp(&z(b))).unwrap();
    assert_eq!(contact[lowest], 1.0);
    let tread: Vec<usize> = (0..n_phi).map(|i| i * n_psi + n_psi / 2).collect();
    let highest_contact = tread
        .iter()
        .filter(|&&k| contact[k] == 1.0)
        .map(|&k| z(k))
        .fold(f64::NEG_INFINITY, f64::max);
    let lowest_free = tread
        .iter()
        .filter(|&&k| contact[k] == 0.0)
        .map(|&k| z(k))
        .fold(f64::INFINITY, f64::min);
    for &k in &tread {
        if contact[k] == 1.0 {
            assert!(z(k).abs() < 1e-9 * R, "contact point at z = {}", z(k));
            // ... and near the bottom of the wheel, under the axle (|x| < 10 cm).
            assert!(points[3 * k].abs() < 0.1);
        }
    }
    assert!(
        highest_contact < lowest_free,
        "{highest_contact} vs {lowest_free}"
    );
    assert!(
        z(lowest) > -0.01 * R,
        "the sidewall dips at most slightly: {}",
        z(lowest)
    );
}

#[test]
fn glb_imports_and_validates_with_two_meshes() {
    // The default scale (5), then true scale.
    for scale in [None, Some("1")] {
        check_glb(scale);
    }
}

fn check_glb(scale: Option<&str>) {
    let dir = TempDir::new();
    let path = dir.0.join("tyre.glb");
    let mut cmd = tyre();
    cmd.args(["shape", "--load", "500", "--resolution", "120,15", "--out"])
        .arg(&path);
    if let Some(k) = scale {
        cmd.args(["--scale", k]);
    }
    let out = stdout_of(&mut cmd);
    if scale.is_none() {
        // The default scale is printed.
        assert!(out.contains("displacement scale: 5 (default"), "{out}");
    }

    let bytes = std::fs::read(&path).unwrap();
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize,
        bytes.len()
    );
    let (doc, buffers, _) = gltf::import_slice(&bytes).expect("gltf imports and validates it");
    let n = 120 * 15;
    let n_tri = 2 * 120 * 14;

    assert_eq!(doc.meshes().count(), 2);
    assert_eq!(doc.nodes().count(), 2);
    assert_eq!(doc.scenes().next().unwrap().nodes().count(), 2);
    let mut meshes = doc.meshes();
    let deformed = meshes.next().unwrap();
    let undeformed = meshes.next().unwrap();
    assert_eq!(deformed.name(), Some("deformed"));
    assert_eq!(undeformed.name(), Some("undeformed"));
    assert_eq!(
        deformed.primitives().count(),
        2,
        "free part and contact arc"
    );

    let mut total_indices = 0;
    let mut contact_y = Vec::new();
    let mut all_y = Vec::new();
    for (m, mesh) in [deformed.clone(), undeformed.clone()].iter().enumerate() {
        for (p, prim) in mesh.primitives().enumerate() {
            let position = prim.get(&gltf::Semantic::Positions).unwrap();
            assert_eq!(position.count(), n);
            assert_eq!(prim.get(&gltf::Semantic::Normals).unwrap().count(), n);
            let reader = prim.reader(|b| Some(&buffers[b.index()]));
            let positions: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            assert_eq!(positions.len(), n);
            // POSITION min/max equal the data's.
            let min: Vec<f64> = serde_json::from_value(position.min().unwrap()).unwrap();
            let max: Vec<f64> = serde_json::from_value(position.max().unwrap()).unwrap();
            for c in 0..3 {
                let lo = positions.iter().map(|q| q[c]).fold(f32::INFINITY, f32::min);
                let hi = positions
                    .iter()
                    .map(|q| q[c])
                    .fold(f32::NEG_INFINITY, f32::max);
                assert_eq!(min[c] as f32, lo, "serde_json parses to within one f64 ulp");
                assert_eq!(max[c] as f32, hi);
            }
            // Normals are unit vectors.
            for v in reader.read_normals().unwrap() {
                let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                assert!((len - 1.0).abs() < 1e-5);
            }
            let indices: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            assert_eq!(indices.len() % 3, 0);
            assert!(indices.iter().all(|&k| (k as usize) < n));
            if m == 0 {
                total_indices += indices.len();
                let colours: Vec<[f32; 3]> =
                    reader.read_colors(0).unwrap().into_rgb_f32().collect();
                assert_eq!(colours.len(), n);
                assert!(colours.iter().flatten().all(|c| (0.0..=1.0).contains(c)));
                let ys = indices.iter().map(|&k| positions[k as usize][1]);
                if p == 1 {
                    contact_y.extend(ys);
                } else {
                    all_y.extend(ys);
                }
            } else {
                assert_eq!(indices.len(), 3 * n_tri);
                let material = prim.material();
                assert_eq!(material.alpha_mode(), gltf::material::AlphaMode::Blend);
                assert!(material.pbr_metallic_roughness().base_color_factor()[3] < 1.0);
            }
        }
    }
    // The two primitives of the deformed mesh together hold every triangle once.
    assert_eq!(total_indices, 3 * n_tri);
    // glTF is y up: the contact arc is at the bottom of the deformed tyre. At true scale its
    // lowest point is the lowest of the mesh and its tread line is on the ground Y = 0; at
    // scale K the flattening is exaggerated into a dent (tyre::mesh docs), so only "near the
    // ground" holds there.
    let lowest_free = all_y.iter().copied().fold(f32::INFINITY, f32::min);
    let lowest_contact = contact_y.iter().copied().fold(f32::INFINITY, f32::min);
    let highest_contact = contact_y.iter().copied().fold(f32::NEG_INFINITY, f32::max);
    assert!(!contact_y.is_empty());
    if scale == Some("1") {
        assert!(
            lowest_contact <= lowest_free,
            "{lowest_contact} vs {lowest_free}"
        );
        assert!(lowest_contact.abs() < 1e-3, "{lowest_contact}");
    }
    // The contact triangles span the bottom of the sidewall, from the tread line (near the
    // ground) up to the beads (below the axle).
    assert!(lowest_contact.abs() < 0.1 * R as f32, "{lowest_contact}");
    assert!(highest_contact < 0.6 * R as f32, "{highest_contact}");
    // The tyre is about 2 r across.
    let (lo, hi) = {
        let p = deformed.primitives().next().unwrap();
        let b = p.bounding_box();
        (b.min, b.max)
    };
    assert!(((hi[0] - lo[0]) as f64 - 2.0 * R).abs() < 0.01);
}

#[test]
fn other_extensions_and_bad_values_exit_2() {
    let dir = TempDir::new();
    for (args, needle) in [
        (vec!["--out", "x.obj"], "unsupported 3D format `.obj`"),
        (vec!["--out", "x"], "no extension"),
        (vec!["--out", "x.vtu", "--scale", "0"], "--scale"),
        (vec!["--out", "x.vtu", "--scale", "-2"], "--scale"),
        (
            vec!["--out", "x.glb", "--resolution", "100,20"],
            "--resolution NPSI",
        ),
        (
            vec!["--out", "x.glb", "--resolution", "2,21"],
            "--resolution NPHI",
        ),
    ] {
        let err = stderr_of_failure(
            tyre()
                .current_dir(&dir.0)
                .args(["shape", "--load", "300"])
                .args(&args),
            2,
        );
        assert!(err.contains(needle), "{args:?}: {err}");
    }
    // Nothing was written.
    assert_eq!(std::fs::read_dir(&dir.0).unwrap().count(), 0);
}
