//! Binary glTF 2.0 (`.glb`) via `gltf-json`; the GLB container (12-byte header, a JSON chunk
//! padded with spaces, a BIN chunk padded with zeros, both 4-byte aligned) is written here.
//!
//! Coordinates: glTF is y-up, so the mesh's ground frame (x forward, y axle, z up) is stored as
//! glTF `(X, Y, Z) = (x, z, −y)` (a rotation, still right-handed), in metres; the ground is
//! `Y = 0`.
//!
//! Contents:
//! * mesh 0 `deformed` (node `deformed tyre`): the deformed sidewall at the mesh's scale, with
//!   `POSITION` (min/max set), `NORMAL` and `COLOR_0` (a viridis-like colour map of the true
//!   displacement magnitude, dark blue = 0 to yellow = the largest); primitive 0 is the free
//!   part (material `sidewall`), primitive 1 the triangles of the contact arc (material
//!   `contact arc`, tinted red),
//! * mesh 1 `undeformed` (node `undeformed tyre`): the undeformed torus section, one
//!   primitive, semi-transparent grey (material `undeformed`, alpha 0.25, blended).

use std::collections::BTreeMap;

use gltf_json as json;
use json::validation::Checked::Valid;
use json::validation::USize64;
use tyre::mesh::SurfaceMesh;

/// Colour-map control points (viridis, sampled at 0, 0.25, 0.5, 0.75, 1), linear RGB.
const COLOUR_MAP: [[f32; 3]; 5] = [
    [0.267, 0.005, 0.329],
    [0.229, 0.322, 0.546],
    [0.128, 0.567, 0.551],
    [0.369, 0.789, 0.383],
    [0.993, 0.906, 0.144],
];

/// The colour of `t ∈ [0, 1]` on the colour map.
pub fn colour(t: f64) -> [f32; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (COLOUR_MAP.len() - 1) as f64;
    let k = (x.floor() as usize).min(COLOUR_MAP.len() - 2);
    let f = (x - k as f64) as f32;
    let (a, b) = (COLOUR_MAP[k], COLOUR_MAP[k + 1]);
    [0, 1, 2].map(|c| a[c] + f * (b[c] - a[c]))
}

/// Ground frame → glTF (y up).
fn to_gltf(p: [f64; 3]) -> [f32; 3] {
    [p[0] as f32, p[2] as f32, -p[1] as f32]
}

/// The binary buffer under construction: each view starts 4-byte aligned.
struct Bin {
    bytes: Vec<u8>,
    views: Vec<json::buffer::View>,
}

impl Bin {
    fn view(&mut self, data: &[u8], target: json::buffer::Target, name: &str) -> u32 {
        while self.bytes.len() % 4 != 0 {
            self.bytes.push(0);
        }
        let offset = self.bytes.len();
        self.bytes.extend_from_slice(data);
        self.views.push(json::buffer::View {
            buffer: json::Index::new(0),
            byte_length: USize64::from(data.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: Some(name.into()),
            target: Some(Valid(target)),
            extensions: None,
            extras: Default::default(),
        });
        (self.views.len() - 1) as u32
    }
}

fn f32_bytes(v: &[[f32; 3]]) -> Vec<u8> {
    v.iter().flatten().flat_map(|x| x.to_le_bytes()).collect()
}

fn u32_bytes(v: &[u32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

fn accessor(
    view: u32,
    byte_offset: usize,
    count: usize,
    component: json::accessor::ComponentType,
    type_: json::accessor::Type,
    bounds: Option<([f32; 3], [f32; 3])>,
    name: &str,
) -> json::Accessor {
    json::Accessor {
        buffer_view: Some(json::Index::new(view)),
        byte_offset: Some(USize64::from(byte_offset)),
        count: USize64::from(count),
        component_type: Valid(json::accessor::GenericComponentType(component)),
        extensions: None,
        extras: Default::default(),
        type_: Valid(type_),
        min: bounds.map(|(lo, _)| json::Value::from(lo.to_vec())),
        max: bounds.map(|(_, hi)| json::Value::from(hi.to_vec())),
        name: Some(name.into()),
        normalized: false,
        sparse: None,
    }
}

fn bounds(points: &[[f32; 3]]) -> ([f32; 3], [f32; 3]) {
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for p in points {
        for c in 0..3 {
            lo[c] = lo[c].min(p[c]);
            hi[c] = hi[c].max(p[c]);
        }
    }
    (lo, hi)
}

fn material(name: &str, rgba: [f32; 4], blend: bool) -> json::Material {
    let mut m = json::Material {
        name: Some(name.into()),
        double_sided: true,
        ..Default::default()
    };
    m.pbr_metallic_roughness.base_color_factor = json::material::PbrBaseColorFactor(rgba);
    m.pbr_metallic_roughness.metallic_factor = json::material::StrengthFactor(0.0);
    m.pbr_metallic_roughness.roughness_factor = json::material::StrengthFactor(0.8);
    if blend {
        m.alpha_mode = Valid(json::material::AlphaMode::Blend);
    }
    m
}

fn primitive(
    attributes: &[(json::mesh::Semantic, u32)],
    indices: u32,
    material: u32,
) -> json::mesh::Primitive {
    json::mesh::Primitive {
        attributes: attributes
            .iter()
            .map(|(s, a)| (Valid(s.clone()), json::Index::new(*a)))
            .collect::<BTreeMap<_, _>>(),
        extensions: None,
        extras: Default::default(),
        indices: Some(json::Index::new(indices)),
        material: Some(json::Index::new(material)),
        mode: Valid(json::mesh::Mode::Triangles),
        targets: None,
    }
}

/// The `.glb` file of `mesh`, as bytes.
pub fn encode(mesh: &SurfaceMesh) -> anyhow::Result<Vec<u8>> {
    use json::accessor::{ComponentType, Type};
    use json::buffer::Target;
    use json::mesh::Semantic;

    let n = mesh.positions.len();
    let deformed: Vec<[f32; 3]> = mesh.positions.iter().map(|&p| to_gltf(p)).collect();
    let undeformed: Vec<[f32; 3]> = mesh.undeformed.iter().map(|&p| to_gltf(p)).collect();
    let normals = |points: &[[f64; 3]]| -> Vec<[f32; 3]> {
        mesh.vertex_normals(points)
            .into_iter()
            .map(|v| {
                let g = [v[0], v[2], -v[1]];
                let len = (g[0] * g[0] + g[1] * g[1] + g[2] * g[2]).sqrt();
                if len > 0.0 {
                    g.map(|c| (c / len) as f32)
                } else {
                    [0.0, 1.0, 0.0]
                }
            })
            .collect()
    };
    let max_disp = mesh.max_displacement();
    let colours: Vec<[f32; 3]> = mesh
        .displacement_magnitude
        .iter()
        .map(|&d| colour(if max_disp > 0.0 { d / max_disp } else { 0.0 }))
        .collect();
    // Free triangles first, then the contact arc's, so that one accessor spans all of them.
    let (contact, free): (Vec<[u32; 3]>, Vec<[u32; 3]>) = mesh
        .triangles
        .iter()
        .partition(|t| t.iter().all(|&k| mesh.in_contact[k as usize]));
    let indices: Vec<u32> = free.iter().chain(&contact).flatten().copied().collect();

    let mut bin = Bin {
        bytes: Vec::new(),
        views: Vec::new(),
    };
    let v_pos = bin.view(
        &f32_bytes(&deformed),
        Target::ArrayBuffer,
        "deformed positions",
    );
    let v_nrm = bin.view(
        &f32_bytes(&normals(&mesh.positions)),
        Target::ArrayBuffer,
        "deformed normals",
    );
    let v_col = bin.view(&f32_bytes(&colours), Target::ArrayBuffer, "colours");
    let v_upos = bin.view(
        &f32_bytes(&undeformed),
        Target::ArrayBuffer,
        "undeformed positions",
    );
    let v_unrm = bin.view(
        &f32_bytes(&normals(&mesh.undeformed)),
        Target::ArrayBuffer,
        "undeformed normals",
    );
    let v_idx = bin.view(&u32_bytes(&indices), Target::ElementArrayBuffer, "indices");
    while bin.bytes.len() % 4 != 0 {
        bin.bytes.push(0);
    }

    let mut root = json::Root::default();
    root.asset.generator = Some(format!("tyre-cli {}", env!("CARGO_PKG_VERSION")));
    root.buffers.push(json::Buffer {
        byte_length: USize64::from(bin.bytes.len()),
        name: Some("mesh data".into()),
        uri: None,
        extensions: None,
        extras: Default::default(),
    });
    root.buffer_views = std::mem::take(&mut bin.views);
    let a = &mut root.accessors;
    let mut push = |acc: json::Accessor| {
        a.push(acc);
        (a.len() - 1) as u32
    };
    let a_pos = push(accessor(
        v_pos,
        0,
        n,
        ComponentType::F32,
        Type::Vec3,
        Some(bounds(&deformed)),
        "deformed POSITION",
    ));
    let a_nrm = push(accessor(
        v_nrm,
        0,
        n,
        ComponentType::F32,
        Type::Vec3,
        None,
        "deformed NORMAL",
    ));
    let a_col = push(accessor(
        v_col,
        0,
        n,
        ComponentType::F32,
        Type::Vec3,
        None,
        "COLOR_0",
    ));
    let a_upos = push(accessor(
        v_upos,
        0,
        n,
        ComponentType::F32,
        Type::Vec3,
        Some(bounds(&undeformed)),
        "undeformed POSITION",
    ));
    let a_unrm = push(accessor(
        v_unrm,
        0,
        n,
        ComponentType::F32,
        Type::Vec3,
        None,
        "undeformed NORMAL",
    ));
    let a_free = push(accessor(
        v_idx,
        0,
        3 * free.len(),
        ComponentType::U32,
        Type::Scalar,
        None,
        "free-arc indices",
    ));
    let a_contact = push(accessor(
        v_idx,
        12 * free.len(),
        3 * contact.len(),
        ComponentType::U32,
        Type::Scalar,
        None,
        "contact-arc indices",
    ));
    let a_all = push(accessor(
        v_idx,
        0,
        indices.len(),
        ComponentType::U32,
        Type::Scalar,
        None,
        "all indices",
    ));

    root.materials = vec![
        material("sidewall", [1.0, 1.0, 1.0, 1.0], false),
        material("contact arc", [1.0, 0.25, 0.2, 1.0], false),
        material("undeformed", [0.6, 0.6, 0.6, 0.25], true),
    ];
    let deformed_attrs = [
        (Semantic::Positions, a_pos),
        (Semantic::Normals, a_nrm),
        (Semantic::Colors(0), a_col),
    ];
    let mut deformed_prims = vec![primitive(&deformed_attrs, a_free, 0)];
    if !contact.is_empty() {
        deformed_prims.push(primitive(&deformed_attrs, a_contact, 1));
    }
    root.meshes = vec![
        json::Mesh {
            name: Some("deformed".into()),
            primitives: deformed_prims,
            extensions: None,
            extras: Default::default(),
            weights: None,
        },
        json::Mesh {
            name: Some("undeformed".into()),
            primitives: vec![primitive(
                &[(Semantic::Positions, a_upos), (Semantic::Normals, a_unrm)],
                a_all,
                2,
            )],
            extensions: None,
            extras: Default::default(),
            weights: None,
        },
    ];
    root.nodes = vec![
        json::Node {
            mesh: Some(json::Index::new(0)),
            name: Some(format!("deformed tyre (displacements x {})", mesh.scale)),
            ..Default::default()
        },
        json::Node {
            mesh: Some(json::Index::new(1)),
            name: Some("undeformed tyre".into()),
            ..Default::default()
        },
    ];
    root.scenes = vec![json::Scene {
        name: Some("tyre".into()),
        nodes: vec![json::Index::new(0), json::Index::new(1)],
        extensions: None,
        extras: Default::default(),
    }];
    root.scene = Some(json::Index::new(0));

    let mut json_bytes = json::serialize::to_vec(&root)?;
    while json_bytes.len() % 4 != 0 {
        json_bytes.push(b' ');
    }
    let total = 12 + 8 + json_bytes.len() + 8 + bin.bytes.len();
    let total = u32::try_from(total)
        .map_err(|_| anyhow::anyhow!("the mesh is too large for a binary glTF file (4 GiB)"))?;
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&total.to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    out.extend_from_slice(&(bin.bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin.bytes);
    Ok(out)
}
