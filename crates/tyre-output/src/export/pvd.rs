//! A simulation's deformed sidewall over time as a ParaView time series: one `.vtu` file per
//! frame ([`super::vtu`], same contents) and a `.pvd` collection that lists them with their
//! times.
//!
//! Layout: `DIR/STEM.pvd` and the frames `DIR/STEM/STEM_0000.vtu`, `STEM_0001.vtu`, … (four
//! digits, more when there are more frames), referenced from the `.pvd` by relative paths
//! (`STEM/STEM_0000.vtu`), so the collection can be moved together with its folder. An
//! existing folder is reused: the frames are overwritten, other files in it are left alone; the
//! folder's parent must exist. Every file is written atomically ([`crate::file`]), the collection
//! last, so a failed or killed run leaves no partial frame and no collection.
//!
//! Frame: each [`SurfaceMesh`] is in the frame of the [`tyre::mesh`] docs at its instant (origin
//! on the ground under the wheel centre, x along the wheel's heading, z up); the files hold
//! the points in the **world (inertial) frame**, `(X1, X2, 0) + Γ3(β) p` (D5.1): rotated about
//! the vertical by the yaw β, then moved by the centre's ground position `(X1, X2)`. The
//! vectors `displacement` and `undeformed` are rotated and moved the same way (the
//! displacement is only rotated), so "Warp By Vector" works as for one `.vtu`.
//!
//! The collection (ParaView's format, read by its "PVD reader"):
//!
//! ```xml
//! <?xml version="1.0"?>
//! <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//!   <Collection>
//!     <DataSet timestep="0" group="" part="0" file="run/run_0000.vtu"/>
//!     …
//!   </Collection>
//! </VTKFile>
//! ```
//!
//! with `timestep` in seconds (shortest decimal that reads back as the same `f64`).

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::bail;
use tyre::mesh::SurfaceMesh;

use super::vtu;
use crate::file::{io_message, OutputFile};
use crate::text::esc;

/// One instant of a simulation.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Time `t`, s.
    pub time: f64,
    /// The deformed sidewall at `t`, in the frame of the [`tyre::mesh`] docs (the disc's,
    /// yawed with it, origin on the ground under the centre).
    pub mesh: SurfaceMesh,
    /// The wheel centre's ground position `(X1, X2)`, m (inertial axes).
    pub hub: [f64; 2],
    /// The yaw `β`, rad, about the vertical (counter-clockwise seen from above).
    pub yaw: f64,
}

impl Frame {
    /// A point of the mesh frame in the world frame: `(X1, X2, 0) + Γ3(β) p`.
    pub fn to_world(&self, p: [f64; 3]) -> [f64; 3] {
        let (s, c) = self.yaw.sin_cos();
        [
            self.hub[0] + c * p[0] - s * p[1],
            self.hub[1] + s * p[0] + c * p[1],
            p[2],
        ]
    }

    /// The frame's mesh with its points ([`SurfaceMesh::positions`] and
    /// [`SurfaceMesh::undeformed`]) in the world frame; everything else as it is.
    pub fn world_mesh(&self) -> SurfaceMesh {
        let mut m = self.mesh.clone();
        for p in m.positions.iter_mut().chain(m.undeformed.iter_mut()) {
            *p = self.to_world(*p);
        }
        m
    }
}

/// Checks `frames`: at least one, finite hub and yaw, finite times that increase strictly.
fn check(frames: &[Frame]) -> anyhow::Result<()> {
    if frames.is_empty() {
        bail!("a time series needs at least one frame");
    }
    for (k, f) in frames.iter().enumerate() {
        if !f.time.is_finite() {
            bail!("frame {k}: time = {} s is not finite", f.time);
        }
        if !(f.hub.iter().all(|x| x.is_finite()) && f.yaw.is_finite()) {
            bail!(
                "frame {k}: hub = ({}, {}) m, yaw = {} rad must be finite",
                f.hub[0],
                f.hub[1],
                f.yaw
            );
        }
        if k > 0 && f.time <= frames[k - 1].time {
            bail!(
                "frame {k}: time {} s does not follow {} s (times must increase)",
                f.time,
                frames[k - 1].time
            );
        }
    }
    Ok(())
}

/// The `.pvd` collection of `files` (relative paths, `/`-separated) at `times` (s).
pub fn collection_xml(times: &[f64], files: &[String]) -> String {
    let mut xml = String::from(
        "<?xml version=\"1.0\"?>\n\
         <VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  \
         <Collection>\n",
    );
    for (t, f) in times.iter().zip(files) {
        // Writing to a String cannot fail.
        let _ = writeln!(
            xml,
            "    <DataSet timestep=\"{t}\" group=\"\" part=\"0\" file=\"{}\"/>",
            esc(f)
        );
    }
    xml.push_str("  </Collection>\n</VTKFile>\n");
    xml
}

/// The file name of frame `k` of `count`: `STEM_0000.vtu`, with four digits or as many as the
/// last frame needs, so the names sort by frame.
pub fn frame_name(stem: &str, k: usize, count: usize) -> String {
    let digits = count.saturating_sub(1).to_string().len().max(4);
    format!("{stem}_{k:0digits$}.vtu")
}

/// Writes `frames` as a ParaView time series: one `.vtu` per frame in the folder next to
/// `pvd_path` named after its stem, then the collection `pvd_path` itself (it must end in
/// `.pvd`); see the module docs. Returns the paths of the `.vtu` files, in frame order.
///
/// Errors: no frames, a time that is not finite or does not increase, a hub or yaw that is
/// not finite, a path that does not end in `.pvd` or whose stem is not UTF-8, and any failure
/// to create the folder or write a file (with the path in the message). Nothing is written
/// when the frames or the path are rejected.
pub fn write_series(frames: &[Frame], pvd_path: &Path) -> anyhow::Result<Vec<PathBuf>> {
    check(frames)?;
    if crate::text::lowercase_extension(pvd_path).as_deref() != Some("pvd") {
        bail!(
            "{}: a time series is written as FILE.pvd (a ParaView collection)",
            pvd_path.display()
        );
    }
    let Some(stem) = pvd_path.file_stem().and_then(|s| s.to_str()) else {
        bail!("{}: the file name must be UTF-8", pvd_path.display());
    };
    let folder = pvd_path.with_file_name(stem);
    if !folder.is_dir() {
        std::fs::create_dir(&folder)
            .map_err(|e| anyhow::anyhow!(io_message("create the folder", &folder, &e)))?;
    }
    let mut written = Vec::with_capacity(frames.len());
    let mut relative = Vec::with_capacity(frames.len());
    for (k, frame) in frames.iter().enumerate() {
        let name = frame_name(stem, k, frames.len());
        let path = folder.join(&name);
        let mut file = OutputFile::create(&path).map_err(anyhow::Error::msg)?;
        vtu::write(&frame.world_mesh(), &mut file)?;
        file.commit().map_err(anyhow::Error::msg)?;
        relative.push(format!("{stem}/{name}"));
        written.push(path);
    }
    let times: Vec<f64> = frames.iter().map(|f| f.time).collect();
    let mut file = OutputFile::create(pvd_path).map_err(anyhow::Error::msg)?;
    file.write_all(collection_xml(&times, &relative).as_bytes())
        .map_err(|e| anyhow::anyhow!(io_message("write", pvd_path, &e)))?;
    file.commit().map_err(anyhow::Error::msg)?;
    Ok(written)
}

#[cfg(test)]
mod tests {
    //! A ParaView time series must hold, frame by frame, the mesh moved into the world: the
    //! tests write one and read it back with independent parsers (roxmltree for the
    //! collection, vtkio's own XML reader for each `.vtu`).

    use std::f64::consts::FRAC_PI_2;
    use std::sync::atomic::{AtomicUsize, Ordering};

    use tyre::mesh::{deformed_sidewall, deformed_sidewall_of};
    use tyre::sidewall::Sidewall;
    use tyre::steady::{solve, OperatingPoint, RollingTyre, SteadyMethod};
    use tyre::{Reading, Tyre};
    use vtkio::model::{Attribute, DataSet, Vtk};

    use super::*;

    const N_PHI: usize = 72;
    const N_PSI: usize = 7;

    /// A fresh directory under the system temp dir, removed on drop.
    struct TempDir(PathBuf);

    impl TempDir {
        fn new() -> Self {
            static COUNTER: AtomicUsize = AtomicUsize::new(0);
            let dir = std::env::temp_dir().join(format!(
                "tyre-cli-pvd-{}-{}",
                std::process::id(),
                COUNTER.fetch_add(1, Ordering::Relaxed)
            ));
            let _ = std::fs::remove_dir_all(&dir);
            std::fs::create_dir_all(&dir).unwrap();
            Self(dir)
        }
    }

    impl Drop for TempDir {
        fn drop(&mut self) {
            let _ = std::fs::remove_dir_all(&self.0);
        }
    }

    /// Meshes of the passenger tyre at 300 N, ε = 2°, true scale: in contact, and the same
    /// tread with no contact (NaN edges, as the rig reports a wheel in the air).
    fn meshes() -> (SurfaceMesh, SurfaceMesh) {
        let tyre = Tyre::preset("passenger").unwrap();
        let sidewall = Sidewall::new(tyre.geometry(), Reading::Consistent);
        let rolling = RollingTyre::new(&tyre, Reading::Consistent);
        let point = OperatingPoint::straight(300.0, 2f64.to_radians());
        let state = solve(&rolling, &point, SteadyMethod::Exact).unwrap();
        let g = tyre.geometry();
        let contact = deformed_sidewall(g, &sidewall, &state, N_PHI, N_PSI, 1.0).unwrap();
        let air = deformed_sidewall_of(
            g,
            &sidewall,
            &state.shape,
            (f64::NAN, f64::NAN),
            contact.centre_height,
            N_PHI,
            N_PSI,
            1.0,
        )
        .unwrap();
        (contact, air)
    }

    fn frames() -> Vec<Frame> {
        let (contact, air) = meshes();
        let frame = |time, mesh: &SurfaceMesh, hub, yaw| Frame {
            time,
            mesh: mesh.clone(),
            hub,
            yaw,
        };
        vec![
            frame(0.0, &contact, [0.0, 0.0], 0.0),
            frame(0.01, &contact, [0.2, 0.0], 0.0),
            frame(0.02, &contact, [0.4, 0.05], 0.1),
            frame(0.035, &air, [-1.5, 2.0], FRAC_PI_2),
        ]
    }

    fn point_array(attrs: &[Attribute], name: &str) -> (usize, Vec<f64>) {
        let a = attrs
            .iter()
            .find(|a| a.name() == name)
            .unwrap_or_else(|| panic!("no point-data array `{name}`"));
        match a {
            Attribute::DataArray(d) => (d.num_comp(), d.data.cast_into::<f64>().unwrap()),
            Attribute::Field { .. } => panic!("`{name}` is a field"),
        }
    }

    fn bounds(points: &[f64]) -> ([f64; 3], [f64; 3]) {
        let p: Vec<[f64; 3]> = points.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        SurfaceMesh::bounds(&p)
    }

    #[test]
    fn series_reads_back_frame_by_frame_in_the_world_frame() {
        let dir = TempDir::new();
        let pvd = dir.0.join("run.pvd");
        let frames = frames();
        let written = write_series(&frames, &pvd).unwrap();
        let expected: Vec<PathBuf> = (0..4)
            .map(|k| dir.0.join("run").join(format!("run_{k:04}.vtu")))
            .collect();
        assert_eq!(written, expected);

        // The collection: one DataSet per frame, increasing time steps equal to the frames'
        // times, relative paths that resolve to the files written.
        let text = std::fs::read_to_string(&pvd).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("the .pvd is well-formed XML");
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "VTKFile");
        assert_eq!(root.attribute("type"), Some("Collection"));
        assert_eq!(root.attribute("version"), Some("0.1"));
        let collection: Vec<_> = root.children().filter(|n| n.is_element()).collect();
        assert_eq!(collection.len(), 1);
        assert_eq!(collection[0].tag_name().name(), "Collection");
        let sets: Vec<_> = collection[0]
            .children()
            .filter(|n| n.is_element())
            .collect();
        assert_eq!(sets.len(), frames.len());
        let mut last = f64::NEG_INFINITY;
        for (k, set) in sets.iter().enumerate() {
            assert_eq!(set.tag_name().name(), "DataSet");
            assert_eq!(set.attribute("part"), Some("0"));
            let t: f64 = set.attribute("timestep").unwrap().parse().unwrap();
            assert_eq!(t, frames[k].time, "time steps read back exactly");
            assert!(t > last);
            last = t;
            let file = set.attribute("file").unwrap();
            assert!(Path::new(file).is_relative(), "{file}");
            assert_eq!(dir.0.join(file), written[k]);
        }

        let n = N_PHI * N_PSI;
        let r = 0.3135; // tread radius of the passenger preset, m
        for (k, (path, frame)) in written.iter().zip(&frames).enumerate() {
            let vtk = Vtk::import(path).expect("vtkio parses the frame");
            let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
                panic!("frame {k}: not an unstructured grid");
            };
            assert_eq!(pieces.len(), 1);
            let piece = pieces[0].load_piece_data(None).unwrap();
            let points: Vec<f64> = piece.points.cast_into().unwrap();
            assert_eq!(points.len(), 3 * n, "frame {k}");
            assert_eq!(piece.cells.types.len(), 2 * N_PHI * (N_PSI - 1));

            // Every point is the mesh point moved into the world frame.
            for (i, p) in frame.mesh.positions.iter().enumerate() {
                let q = frame.to_world(*p);
                for c in 0..3 {
                    assert!((points[3 * i + c] - q[c]).abs() < 1e-12, "frame {k}");
                }
            }
            // The translation and the yaw in the bounds: the mesh frame's box is centred
            // under the wheel centre to within the deformation (a few mm); in the world it
            // is centred on the hub, and a quarter turn swaps its x and y extents.
            let (lo0, hi0) = SurfaceMesh::bounds(&frame.mesh.positions);
            let (lo, hi) = bounds(&points);
            let (mid, width) = (
                [0, 1].map(|c| 0.5 * (lo[c] + hi[c])),
                [0, 1].map(|c| hi[c] - lo[c]),
            );
            for c in 0..2 {
                assert!((mid[c] - frame.hub[c]).abs() < 0.03, "frame {k}: {mid:?}");
            }
            assert_eq!((lo[2], hi[2]), (lo0[2], hi0[2]));
            if frame.yaw == FRAC_PI_2 {
                // A quarter turn counter-clockwise seen from above: the heading x becomes the
                // world's +y, the axle y its −x.
                for (i, p) in frame.mesh.positions.iter().enumerate() {
                    let q = [frame.hub[0] - p[1], frame.hub[1] + p[0], p[2]];
                    for c in 0..3 {
                        assert!((points[3 * i + c] - q[c]).abs() < 1e-12);
                    }
                }
                assert!((width[1] - (hi0[0] - lo0[0])).abs() < 1e-12);
                assert!((width[0] - (hi0[1] - lo0[1])).abs() < 1e-12);
            } else if frame.yaw == 0.0 {
                for c in 0..2 {
                    let mid0 = 0.5 * (lo0[c] + hi0[c]);
                    assert!((mid[c] - frame.hub[c] - mid0).abs() < 1e-12);
                    assert!((width[c] - (hi0[c] - lo0[c])).abs() < 1e-12);
                }
                // The tyre is about 2r long.
                assert!((width[0] - 2.0 * r).abs() < 0.01, "{width:?}");
            }

            // Point data: displacement rotated with the points (points = undeformed +
            // displacement at true scale, |displacement| = magnitude); the contact arc at the
            // bottom, under the hub, where the frame has contact, and nowhere otherwise.
            let attrs = &piece.data.point;
            let (_, magnitude) = point_array(attrs, vtu::DISPLACEMENT_MAGNITUDE);
            let (_, displacement) = point_array(attrs, vtu::DISPLACEMENT);
            let (_, undeformed) = point_array(attrs, vtu::UNDEFORMED);
            let (c, contact) = point_array(attrs, vtu::IN_CONTACT);
            assert_eq!((c, contact.len()), (1, n));
            for i in 0..n {
                let d = &displacement[3 * i..3 * i + 3];
                assert!(
                    ((d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt() - magnitude[i]).abs() < 1e-12
                );
                for c in 0..3 {
                    assert!((undeformed[3 * i + c] + d[c] - points[3 * i + c]).abs() < 1e-12);
                }
            }
            let in_contact: Vec<usize> = (0..n).filter(|&i| contact[i] == 1.0).collect();
            assert!(contact.iter().all(|&c| c == 0.0 || c == 1.0));
            if frame.mesh.in_contact.iter().any(|&b| b) {
                assert!(!in_contact.is_empty() && in_contact.len() % N_PSI == 0);
                assert!(
                    in_contact.len() < n / 10,
                    "a short arc: {}",
                    in_contact.len()
                );
                for &i in &in_contact {
                    let (x, y, z) = (points[3 * i], points[3 * i + 1], points[3 * i + 2]);
                    assert!(
                        (x - frame.hub[0]).hypot(y - frame.hub[1]) < 0.15,
                        "frame {k}"
                    );
                    assert!(z < 0.5 * r, "frame {k}: z = {z}");
                }
            } else {
                assert!(in_contact.is_empty(), "frame {k}");
            }
        }
    }

    #[test]
    fn bad_frames_or_paths_are_rejected_and_nothing_is_written() {
        let dir = TempDir::new();
        let good = frames();
        let mut back_in_time = good.clone();
        back_in_time[2].time = back_in_time[1].time;
        let mut nan_hub = good.clone();
        nan_hub[1].hub[0] = f64::NAN;
        let mut nan_time = good.clone();
        nan_time[0].time = f64::NAN;
        for (frames, name, needle) in [
            (&[][..], "a.pvd", "at least one frame"),
            (&back_in_time[..], "b.pvd", "times must increase"),
            (&nan_hub[..], "c.pvd", "must be finite"),
            (&nan_time[..], "d.pvd", "not finite"),
            (&good[..], "e.vtu", "FILE.pvd"),
            (&good[..], "f", "FILE.pvd"),
        ] {
            let e = write_series(frames, &dir.0.join(name)).unwrap_err();
            assert!(e.to_string().contains(needle), "{name}: {e}");
        }
        assert_eq!(std::fs::read_dir(&dir.0).unwrap().count(), 0);
    }

    #[test]
    fn many_frames_and_special_names() {
        // More than 10⁴ frames get five digits, so the names still sort by frame; a stem with
        // XML specials is escaped in the collection and reads back as written.
        assert_eq!(frame_name("run", 7, 1), "run_0007.vtu");
        assert_eq!(frame_name("run", 9_999, 10_000), "run_9999.vtu");
        assert_eq!(frame_name("run", 7, 10_001), "run_00007.vtu");
        let names: Vec<String> = (0..10_001)
            .map(|k| format!("a&b/{}", frame_name("a&b", k, 10_001)))
            .collect();
        let mut sorted = names.clone();
        sorted.sort();
        assert_eq!(sorted, names);
        let times: Vec<f64> = (0..10_001).map(|k| k as f64 * 1e-3).collect();
        let xml = collection_xml(&times, &names);
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let files: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("DataSet"))
            .map(|n| n.attribute("file").unwrap())
            .collect();
        assert_eq!(files.len(), 10_001);
        assert_eq!(files[10_000], "a&b/a&b_10000.vtu");
        let t: f64 = doc
            .descendants()
            .filter(|n| n.has_tag_name("DataSet"))
            .nth(123)
            .unwrap()
            .attribute("timestep")
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(t, 0.123);
    }
}
