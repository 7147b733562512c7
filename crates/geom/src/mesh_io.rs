//! Mesh and point-cloud files: PLY (ply-rs-bw), OBJ (tobj) and binary glTF (gltf-json).
//!
//! Readers name the file and the element at fault. Writers check their input first, then write a
//! temporary file in the target directory and rename it over the target, so a failed write
//! leaves nothing half-written behind.

use crate::error::GeomError;
use crate::mesh::TriMesh;
use crate::transform::Pose;
use glam::{Mat3, Quat, Vec3};
use ply_rs_bw::parser::Parser;
use ply_rs_bw::ply::{
    Addable, ElementDef, Encoding, Ply, Property, PropertyAccess, PropertyAccessResult, PropertyDef, PropertyType,
    ScalarType,
};
use ply_rs_bw::writer::Writer;
use std::fs::{File, OpenOptions};
use std::io::{BufReader, BufWriter, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

// ---------------------------------------------------------------------------------------------
// Atomic writes

static TMP_COUNTER: AtomicU64 = AtomicU64::new(0);

/// Writes `path` through a uniquely named temporary file beside it, synced and then renamed.
fn write_atomic(path: &Path, write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>) -> Result<(), GeomError> {
    let name = path
        .file_name()
        .ok_or_else(|| GeomError::io(path, std::io::Error::new(std::io::ErrorKind::InvalidInput, "not a file path")))?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let tmp = dir.join(format!(
        ".{}.{}-{}.tmp",
        name.to_string_lossy(),
        std::process::id(),
        TMP_COUNTER.fetch_add(1, Ordering::Relaxed)
    ));
    let result = (|| {
        let file = OpenOptions::new().write(true).create_new(true).open(&tmp)?;
        let mut w = BufWriter::new(file);
        write(&mut w)?;
        let file = w.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&tmp, path)
    })();
    result.map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        GeomError::io(path, e)
    })
}

// ---------------------------------------------------------------------------------------------
// PLY

/// One PLY element as the writer sees it (vertex or face): fixed fields, no per-element map.
#[derive(Clone, Copy, Debug, Default)]
struct PlyOut {
    xyz: [f32; 3],
    rgb: [u8; 3],
    label: i32,
    face: [i32; 3],
}

impl PropertyAccess for PlyOut {
    fn new() -> Self {
        Self::default()
    }
    fn get_float(&self, name: &str) -> Option<f32> {
        match name {
            "x" => Some(self.xyz[0]),
            "y" => Some(self.xyz[1]),
            "z" => Some(self.xyz[2]),
            _ => None,
        }
    }
    fn get_uchar(&self, name: &str) -> Option<u8> {
        match name {
            "red" => Some(self.rgb[0]),
            "green" => Some(self.rgb[1]),
            "blue" => Some(self.rgb[2]),
            _ => None,
        }
    }
    fn get_int(&self, name: &str) -> Option<i32> {
        (name == "label").then_some(self.label)
    }
    fn get_list_int(&self, name: &str) -> Option<&[i32]> {
        (name == "vertex_indices").then_some(&self.face[..])
    }
}

/// One PLY element as the reader keeps it: coordinates, an optional label and an optional
/// index list, whatever their declared types.
#[derive(Clone, Debug, Default)]
struct PlyIn {
    xyz: [f64; 3],
    label: i64,
    list: Vec<i64>,
}

fn scalar_f64(p: &Property) -> Option<f64> {
    Some(match *p {
        Property::Char(v) => v as f64,
        Property::UChar(v) => v as f64,
        Property::Short(v) => v as f64,
        Property::UShort(v) => v as f64,
        Property::Int(v) => v as f64,
        Property::UInt(v) => v as f64,
        Property::Float(v) => v as f64,
        Property::Double(v) => v,
        _ => return None,
    })
}

fn scalar_i64(p: &Property) -> Option<i64> {
    Some(match *p {
        Property::Char(v) => v as i64,
        Property::UChar(v) => v as i64,
        Property::Short(v) => v as i64,
        Property::UShort(v) => v as i64,
        Property::Int(v) => v as i64,
        Property::UInt(v) => v as i64,
        _ => return None,
    })
}

fn list_i64(p: Property) -> Option<Vec<i64>> {
    Some(match p {
        Property::ListChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUChar(v) => v.into_iter().map(i64::from).collect(),
        Property::ListShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUShort(v) => v.into_iter().map(i64::from).collect(),
        Property::ListInt(v) => v.into_iter().map(i64::from).collect(),
        Property::ListUInt(v) => v.into_iter().map(i64::from).collect(),
        _ => return None,
    })
}

impl PropertyAccess for PlyIn {
    fn new() -> Self {
        Self::default()
    }
    fn set_property(&mut self, name: &str, p: Property) -> PropertyAccessResult {
        let axis = match name {
            "x" => Some(0),
            "y" => Some(1),
            "z" => Some(2),
            _ => None,
        };
        if let Some(a) = axis {
            return match scalar_f64(&p) {
                Some(v) => {
                    self.xyz[a] = v;
                    PropertyAccessResult::Set
                }
                None => PropertyAccessResult::UnsupportedType,
            };
        }
        match name {
            "label" => match scalar_i64(&p) {
                Some(v) => {
                    self.label = v;
                    PropertyAccessResult::Set
                }
                None => PropertyAccessResult::UnsupportedType,
            },
            "vertex_indices" | "vertex_index" => match list_i64(p) {
                Some(v) => {
                    self.list = v;
                    PropertyAccessResult::Set
                }
                None => PropertyAccessResult::UnsupportedType,
            },
            // Normals, colours, texture coordinates, ...: not needed here.
            _ => PropertyAccessResult::Ignored,
        }
    }
}

fn is_integer(t: &ScalarType) -> bool {
    !matches!(t, ScalarType::Float | ScalarType::Double)
}

fn scalar_def(name: &str, t: ScalarType) -> PropertyDef {
    PropertyDef::new(name.to_string(), PropertyType::Scalar(t))
}

/// The `vertex` element definition and payload for the writers.
/// Refuses colours or labels of another length than the points, a label an int cannot hold, or
/// a point that is not finite.
fn check_vertex_data(points: &[Vec3], colors: Option<&[[u8; 3]]>, labels: Option<&[u32]>) -> Result<(), GeomError> {
    if let Some(c) = colors
        && c.len() != points.len()
    {
        return Err(GeomError::Invalid(format!("PLY: {} colours for {} vertices", c.len(), points.len())));
    }
    if let Some(l) = labels {
        if l.len() != points.len() {
            return Err(GeomError::Invalid(format!("PLY: {} labels for {} points", l.len(), points.len())));
        }
        if let Some(i) = l.iter().position(|&v| v > i32::MAX as u32) {
            return Err(GeomError::Invalid(format!("PLY: label {} of point {i} does not fit the int property", l[i])));
        }
    }
    if let Some(i) = points.iter().position(|p| !p.is_finite()) {
        return Err(GeomError::Invalid(format!("PLY: vertex {i} is not finite ({})", points[i])));
    }
    Ok(())
}

fn vertex_element(
    points: &[Vec3],
    colors: Option<&[[u8; 3]]>,
    labels: Option<&[u32]>,
) -> Result<(ElementDef, Vec<PlyOut>), GeomError> {
    check_vertex_data(points, colors, labels)?;
    let mut def = ElementDef::new("vertex".to_string());
    for a in ["x", "y", "z"] {
        def.properties.add(scalar_def(a, ScalarType::Float));
    }
    if colors.is_some() {
        for c in ["red", "green", "blue"] {
            def.properties.add(scalar_def(c, ScalarType::UChar));
        }
    }
    if labels.is_some() {
        def.properties.add(scalar_def("label", ScalarType::Int));
    }
    let payload = points
        .iter()
        .enumerate()
        .map(|(i, p)| PlyOut {
            xyz: p.to_array(),
            rgb: colors.map_or([0; 3], |c| c[i]),
            label: labels.map_or(0, |l| l[i] as i32),
            face: [0; 3],
        })
        .collect();
    Ok((def, payload))
}

fn write_ply_elements(path: &Path, elements: Vec<(ElementDef, Vec<PlyOut>)>) -> Result<(), GeomError> {
    let mut ply = Ply::<PlyOut>::new();
    ply.header.encoding = Encoding::BinaryLittleEndian;
    ply.header.comments.push("written by kinediff".to_string());
    for (def, payload) in elements {
        ply.payload.insert(def.name.clone(), payload);
        ply.header.elements.add(def);
    }
    write_atomic(path, |w| Writer::new().write_ply(w, &mut ply).map(|_| ()))
}

/// Writes a triangle mesh as binary little-endian PLY (float x, y, z; optional uchar
/// red, green, blue per vertex; faces as `vertex_indices` uchar/int lists).
pub fn write_ply(path: impl AsRef<Path>, mesh: &TriMesh, colors: Option<&[[u8; 3]]>) -> Result<(), GeomError> {
    let path = path.as_ref();
    mesh.validate()?;
    if mesh.vertices.len() > i32::MAX as usize {
        return Err(GeomError::Invalid("PLY: more vertices than an int index can address".into()));
    }
    let vertex = vertex_element(&mesh.vertices, colors, None)?;
    let mut def = ElementDef::new("face".to_string());
    def.properties
        .add(PropertyDef::new("vertex_indices".to_string(), PropertyType::List(ScalarType::UChar, ScalarType::Int)));
    let faces = mesh.faces.iter().map(|f| PlyOut { face: f.map(|i| i as i32), ..PlyOut::default() }).collect();
    write_ply_elements(path, vec![vertex, (def, faces)])
}

/// Writes a point cloud as binary little-endian PLY, with optional colours and an int `label`
/// property per point (the layout [`write_ply`]'s vertices have, written directly: a depth
/// camera's millions of points take tens of milliseconds, not the element writer's seconds).
pub fn write_point_cloud_ply(
    path: impl AsRef<Path>,
    points: &[Vec3],
    colors: Option<&[[u8; 3]]>,
    labels: Option<&[u32]>,
) -> Result<(), GeomError> {
    // The same checks as every PLY vertex element.
    check_vertex_data(points, colors, labels)?;
    let mut header = format!("ply\nformat binary_little_endian 1.0\ncomment written by kinediff\nelement vertex {}\n", points.len());
    header.push_str("property float x\nproperty float y\nproperty float z\n");
    if colors.is_some() {
        header.push_str("property uchar red\nproperty uchar green\nproperty uchar blue\n");
    }
    if labels.is_some() {
        header.push_str("property int label\n");
    }
    header.push_str("end_header\n");
    let stride = 12 + if colors.is_some() { 3 } else { 0 } + if labels.is_some() { 4 } else { 0 };
    let mut body = Vec::with_capacity(points.len() * stride);
    for (i, p) in points.iter().enumerate() {
        for c in p.to_array() {
            body.extend_from_slice(&c.to_le_bytes());
        }
        if let Some(c) = colors {
            body.extend_from_slice(&c[i]);
        }
        if let Some(l) = labels {
            body.extend_from_slice(&(l[i] as i32).to_le_bytes());
        }
    }
    write_atomic(path.as_ref(), |w| {
        w.write_all(header.as_bytes())?;
        w.write_all(&body)
    })
}

/// Parses a PLY file (ascii or binary) into the crate's element representation.
/// The header's element counts are checked against the bytes after it before any element is
/// read, so a short file claiming billions of vertices is refused at once.
fn parse_ply(path: &Path) -> Result<Ply<PlyIn>, GeomError> {
    let meta = std::fs::metadata(path).map_err(|e| GeomError::io(path, e))?;
    if !meta.is_file() {
        return Err(GeomError::format(path, "not a regular file"));
    }
    let file = File::open(path).map_err(|e| GeomError::io(path, e))?;
    let malformed = |e: ply_rs_bw::parser::ParseError| GeomError::format(path, format!("malformed or truncated PLY: {e}"));
    let parser = Parser::<PlyIn>::new();
    let mut reader = ply_rs_bw::parser::Reader::new(BufReader::new(file));
    let header = parser.read_header(&mut reader).map_err(malformed)?;
    let at = std::io::Seek::stream_position(reader.get_mut()).map_err(|e| GeomError::io(path, e))?;
    check_ply_counts(&header, meta.len().saturating_sub(at)).map_err(|what| GeomError::format(path, what))?;
    let payload = parser.read_payload(&mut reader, &header).map_err(malformed)?;
    let mut ply = Ply::new();
    ply.header = header;
    ply.payload = payload;
    Ok(ply)
}

/// Refuses element counts that need more than the `available` bytes after the header (each
/// binary property takes its size, a list at least its count; each ascii value at least two
/// characters) or an element without properties.
fn check_ply_counts(header: &ply_rs_bw::ply::Header, available: u64) -> Result<(), String> {
    let binary = header.encoding != Encoding::Ascii;
    let mut need: u64 = 0;
    for (name, e) in &header.elements {
        if e.count > 0 && e.properties.is_empty() {
            return Err(format!("PLY element '{name}' has {} entries but no property", e.count));
        }
        let per: u64 = e
            .properties
            .values()
            .map(|p| match (&p.data_type, binary) {
                (PropertyType::Scalar(t), true) | (PropertyType::List(t, _), true) => scalar_size(t),
                (_, false) => 2,
            })
            .sum();
        need = (e.count as u64).checked_mul(per).and_then(|b| need.checked_add(b)).unwrap_or(u64::MAX);
        if need > available {
            return Err(format!(
                "truncated PLY: the header's element counts ('{name}': {}) need at least {need} bytes, but {available} follow the header",
                e.count
            ));
        }
    }
    Ok(())
}

fn scalar_size(t: &ScalarType) -> u64 {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

/// The vertex positions of a parsed PLY; checks the element and its coordinates.
fn ply_vertices(path: &Path, ply: &Ply<PlyIn>) -> Result<Vec<Vec3>, GeomError> {
    let def =
        ply.header.elements.get("vertex").ok_or_else(|| GeomError::format(path, "PLY has no 'vertex' element"))?;
    for a in ["x", "y", "z"] {
        match def.properties.get(a).map(|p| &p.data_type) {
            Some(PropertyType::Scalar(_)) => {}
            Some(PropertyType::List(..)) => {
                return Err(GeomError::format(path, format!("PLY vertex property '{a}' is a list, not a number")));
            }
            None => return Err(GeomError::format(path, format!("PLY 'vertex' element has no '{a}' property"))),
        }
    }
    let elems = ply.payload.get("vertex").map_or(&[][..], |v| &v[..]);
    elems
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let p = Vec3::new(e.xyz[0] as f32, e.xyz[1] as f32, e.xyz[2] as f32);
            if p.is_finite() {
                Ok(p)
            } else {
                Err(GeomError::format(path, format!("PLY vertex {i} is not finite ({p})")))
            }
        })
        .collect()
}

/// Reads a triangle mesh from an ascii or binary PLY file; quads and larger polygons are
/// fan-triangulated. Accepts `vertex_indices` or `vertex_index` face lists of any integer type.
pub fn read_ply(path: impl AsRef<Path>) -> Result<TriMesh, GeomError> {
    let path = path.as_ref();
    let ply = parse_ply(path)?;
    let vertices = ply_vertices(path, &ply)?;
    let def = ply.header.elements.get("face").ok_or_else(|| {
        GeomError::format(path, "PLY has no 'face' element (a point cloud? read it with read_ply_points)")
    })?;
    let list = ["vertex_indices", "vertex_index"]
        .iter()
        .find_map(|n| def.properties.get(*n))
        .ok_or_else(|| GeomError::format(path, "PLY 'face' element has no 'vertex_indices' or 'vertex_index' list"))?;
    match &list.data_type {
        PropertyType::List(_, t) if is_integer(t) => {}
        _ => {
            return Err(GeomError::format(
                path,
                format!("PLY face property '{}' must be a list of integers", list.name),
            ));
        }
    }
    let n = vertices.len() as i64;
    let mut faces = Vec::new();
    for (fi, e) in ply.payload.get("face").map_or(&[][..], |v| &v[..]).iter().enumerate() {
        if e.list.len() < 3 {
            return Err(GeomError::format(
                path,
                format!("PLY face {fi} has {} vertices, at least 3 needed", e.list.len()),
            ));
        }
        if let Some(&bad) = e.list.iter().find(|&&i| i < 0 || i >= n) {
            return Err(GeomError::format(
                path,
                format!("PLY face {fi} refers to vertex {bad}, but there are {n} vertices"),
            ));
        }
        // Fan triangulation: exact for convex polygons, which is what PLY writers emit.
        for k in 1..e.list.len() - 1 {
            faces.push([e.list[0] as u32, e.list[k] as u32, e.list[k + 1] as u32]);
        }
    }
    Ok(TriMesh { vertices, faces })
}

/// Reads the vertices of a PLY file as a point cloud, with the int `label` property when present.
pub fn read_ply_points(path: impl AsRef<Path>) -> Result<(Vec<Vec3>, Option<Vec<u32>>), GeomError> {
    let path = path.as_ref();
    let ply = parse_ply(path)?;
    let points = ply_vertices(path, &ply)?;
    let has_label = match ply.header.elements.get("vertex").and_then(|d| d.properties.get("label")) {
        None => false,
        Some(PropertyDef { data_type: PropertyType::Scalar(t), .. }) if is_integer(t) => true,
        Some(_) => return Err(GeomError::format(path, "PLY vertex property 'label' must be an integer")),
    };
    if !has_label {
        return Ok((points, None));
    }
    let labels = ply
        .payload
        .get("vertex")
        .map_or(&[][..], |v| &v[..])
        .iter()
        .enumerate()
        .map(|(i, e)| {
            u32::try_from(e.label)
                .map_err(|_| GeomError::format(path, format!("PLY vertex {i} has a negative label {}", e.label)))
        })
        .collect::<Result<Vec<u32>, _>>()?;
    Ok((points, Some(labels)))
}

// ---------------------------------------------------------------------------------------------
// OBJ

/// Reads an OBJ file (polygons triangulated, one index per vertex, all objects and groups of the
/// file merged into one mesh; materials are not loaded).
pub fn read_obj(path: impl AsRef<Path>) -> Result<TriMesh, GeomError> {
    let path = path.as_ref();
    // A device or a pipe (a URDF may name /dev/zero) could be read forever.
    if !std::fs::metadata(path).map_err(|e| GeomError::io(path, e))?.is_file() {
        return Err(GeomError::format(path, "not a regular file"));
    }
    let file = File::open(path).map_err(|e| GeomError::io(path, e))?;
    let opts = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    // Materials are irrelevant to geometry; skipping them also avoids failing on a missing .mtl.
    let (models, _) = tobj::load_obj_buf(&mut BufReader::new(file), &opts, |_| Ok((Vec::new(), Default::default())))
        .map_err(|e| GeomError::format(path, format!("malformed OBJ: {e}")))?;
    let mut mesh = TriMesh::default();
    for m in &models {
        let pos = &m.mesh.positions;
        if pos.len() % 3 != 0 || m.mesh.indices.len() % 3 != 0 {
            return Err(GeomError::format(path, format!("OBJ object '{}' has a ragged vertex or index list", m.name)));
        }
        let nv = (pos.len() / 3) as u32;
        if let Some(&bad) = m.mesh.indices.iter().find(|&&i| i >= nv) {
            return Err(GeomError::format(path, format!("OBJ object '{}' refers to vertex {bad} of {nv}", m.name)));
        }
        let off = mesh.vertices.len() as u32;
        for (i, p) in pos.chunks_exact(3).enumerate() {
            let v = Vec3::new(p[0], p[1], p[2]);
            if !v.is_finite() {
                return Err(GeomError::format(path, format!("OBJ object '{}' vertex {i} is not finite", m.name)));
            }
            mesh.vertices.push(v);
        }
        mesh.faces.extend(m.mesh.indices.chunks_exact(3).map(|f| [f[0] + off, f[1] + off, f[2] + off]));
    }
    Ok(mesh)
}

/// Writes a mesh as a Wavefront OBJ (`v` and `f` lines, shortest exact float formatting).
pub fn write_obj(path: impl AsRef<Path>, mesh: &TriMesh) -> Result<(), GeomError> {
    mesh.validate()?;
    write_atomic(path.as_ref(), |w| {
        writeln!(w, "# written by kinediff: {} vertices, {} faces", mesh.vertices.len(), mesh.faces.len())?;
        for v in &mesh.vertices {
            writeln!(w, "v {} {} {}", v.x, v.y, v.z)?;
        }
        for f in &mesh.faces {
            writeln!(w, "f {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1)?;
        }
        Ok(())
    })
}

// ---------------------------------------------------------------------------------------------
// GLB

/// One part of a GLB scene: a named node with its own mesh, colour and pose relative to its parent.
#[derive(Clone, Debug, PartialEq)]
pub struct GlbNode {
    /// Node (and mesh, and material) name.
    pub name: String,
    /// Geometry in the node's local frame (may be empty: the node then has no mesh).
    pub mesh: TriMesh,
    /// Linear RGBA base colour, each in [0, 1]; alpha below 1 selects blending.
    pub color: [f32; 4],
    /// Index of the parent part in the same slice, `None` for a root.
    pub parent: Option<usize>,
    /// Transform from this node's frame to its parent's (or the scene's, for a root).
    pub local: Pose,
}

/// A keyframed animation of some nodes of a GLB: linear interpolation between keyframes.
#[derive(Clone, Debug, PartialEq)]
pub struct GlbAnimation {
    /// The animation's name, as viewers list it.
    pub name: String,
    /// Keyframe times in seconds, strictly increasing.
    pub times: Vec<f32>,
    /// The animated nodes, each with one transform per keyframe.
    pub tracks: Vec<GlbTrack>,
}

/// One node's local transform at every keyframe of a [`GlbAnimation`].
#[derive(Clone, Debug, PartialEq)]
pub struct GlbTrack {
    /// Index of the node (the part) in the written slice.
    pub node: usize,
    /// Unit rotation quaternions, neighbours in the same hemisphere so interpolation takes the
    /// short way.
    pub rotations: Vec<Quat>,
    /// Translations, metres.
    pub translations: Vec<Vec3>,
}

fn check_glb_animations(animations: &[GlbAnimation], n_nodes: usize) -> Result<(), GeomError> {
    for a in animations {
        let bad = |msg: String| Err(GeomError::Invalid(format!("GLB animation '{}': {msg}", a.name)));
        if a.times.is_empty() || a.times.iter().any(|t| !t.is_finite()) || a.times.windows(2).any(|w| w[1] <= w[0]) {
            return bad("keyframe times must be finite and strictly increasing".into());
        }
        for t in &a.tracks {
            if t.node >= n_nodes {
                return bad(format!("node {} out of range ({n_nodes} nodes)", t.node));
            }
            if t.rotations.len() != a.times.len() || t.translations.len() != a.times.len() {
                return bad(format!("node {}: {} rotations and {} translations for {} keyframes", t.node, t.rotations.len(), t.translations.len(), a.times.len()));
            }
            if t.rotations.iter().any(|q| !q.is_finite() || (q.length() - 1.0).abs() > 1e-3) || t.translations.iter().any(|v| !v.is_finite()) {
                return bad(format!("node {}: a rotation is not a unit quaternion or a translation is not finite", t.node));
            }
        }
    }
    Ok(())
}

/// A rotation matrix as a unit quaternion; fails when `m` is not a rotation.
fn rotation_quat(m: &Mat3, part: &str) -> Result<Quat, GeomError> {
    let err = (m.transpose() * *m - Mat3::IDENTITY).to_cols_array().iter().fold(0.0f32, |a, b| a.max(b.abs()));
    if !m.is_finite() || err >= 1e-3 || m.determinant() <= 0.0 {
        return Err(GeomError::Invalid(format!("GLB part '{part}': local.rot is not a rotation matrix")));
    }
    Ok(Quat::from_mat3(m).normalize())
}

/// Checks the parts: parents in range, no cycles, finite geometry, colours and poses.
fn check_glb_parts(parts: &[GlbNode]) -> Result<(), GeomError> {
    for (i, p) in parts.iter().enumerate() {
        p.mesh.validate().map_err(|e| GeomError::Invalid(format!("GLB part {i} '{}': {e}", p.name)))?;
        if p.color.iter().any(|c| !(0.0..=1.0).contains(c)) {
            return Err(GeomError::Invalid(format!("GLB part {i} '{}': colour {:?} outside [0, 1]", p.name, p.color)));
        }
        if !p.local.trans.is_finite() {
            return Err(GeomError::Invalid(format!("GLB part {i} '{}': local.trans is not finite", p.name)));
        }
        // Walking up at most n steps from each node must reach a root.
        let mut cur = i;
        for step in 0..=parts.len() {
            match parts[cur].parent {
                None => break,
                Some(q) if q >= parts.len() => {
                    return Err(GeomError::Invalid(format!(
                        "GLB part {cur} '{}': parent {q} out of range ({} parts)",
                        parts[cur].name,
                        parts.len()
                    )));
                }
                Some(q) => {
                    if step == parts.len() {
                        return Err(GeomError::Invalid(format!(
                            "GLB part {i} '{}': parent links form a cycle",
                            p.name
                        )));
                    }
                    cur = q;
                }
            }
        }
    }
    Ok(())
}

fn pad_to_4(buf: &mut Vec<u8>, byte: u8) {
    while !buf.len().is_multiple_of(4) {
        buf.push(byte);
    }
}

/// Writes the parts as one binary glTF 2.0 file: a node per part (TRS from `local`), linked by
/// `parent`, each with a mesh (POSITION with min/max, NORMAL, u32 indices) and a PBR material.
pub fn write_glb(path: impl AsRef<Path>, parts: &[GlbNode]) -> Result<(), GeomError> {
    write_animated_glb(path, parts, &[])
}

/// Writes `parts` as [`write_glb`] does, with `animations`: keyframed node transforms that any
/// glTF viewer plays.
pub fn write_animated_glb(path: impl AsRef<Path>, parts: &[GlbNode], animations: &[GlbAnimation]) -> Result<(), GeomError> {
    use gltf_json as json;
    use json::validation::Checked::Valid;
    use json::validation::USize64;

    let path = path.as_ref();
    check_glb_parts(parts)?;
    check_glb_animations(animations, parts.len())?;
    let mut root = json::Root {
        asset: json::Asset { generator: Some("kinediff".into()), ..Default::default() },
        ..Default::default()
    };
    let mut bin: Vec<u8> = Vec::new();
    let buffer = json::Index::<json::Buffer>::new(0);
    // Every block is a multiple of 4 bytes (f32 and u32 data), so views stay 4-byte aligned.
    let view = |root: &mut json::Root, bin: &mut Vec<u8>, bytes: &[u8], target: Option<json::buffer::Target>| {
        let offset = bin.len();
        bin.extend_from_slice(bytes);
        root.push(json::buffer::View {
            buffer,
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: Default::default(),
            extras: Default::default(),
        })
    };
    let accessor = |root: &mut json::Root,
                    view: json::Index<json::buffer::View>,
                    count: usize,
                    comp: json::accessor::ComponentType,
                    ty: json::accessor::Type,
                    bounds: Option<(Vec3, Vec3)>| {
        root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: Some(USize64(0)),
            count: USize64::from(count),
            component_type: Valid(json::accessor::GenericComponentType(comp)),
            type_: Valid(ty),
            min: bounds.map(|(lo, _)| json::Value::from(lo.to_array().to_vec())),
            max: bounds.map(|(_, hi)| json::Value::from(hi.to_array().to_vec())),
            name: None,
            normalized: false,
            sparse: None,
            extensions: Default::default(),
            extras: Default::default(),
        })
    };

    let mut nodes = Vec::with_capacity(parts.len());
    for part in parts {
        let mesh = if part.mesh.faces.is_empty() {
            // glTF forbids empty accessors and meshes: a part without faces is a bare node.
            None
        } else {
            let m = &part.mesh;
            let pos: Vec<u8> = m.vertices.iter().flat_map(|v| v.to_array()).flat_map(f32::to_le_bytes).collect();
            let normals = m.vertex_normals();
            let nrm: Vec<u8> = normals
                .iter()
                // Viewers expect unit normals; an isolated vertex gets an arbitrary one.
                .map(|n| if *n == Vec3::ZERO { Vec3::Z } else { *n })
                .flat_map(|n| n.to_array())
                .flat_map(f32::to_le_bytes)
                .collect();
            let idx: Vec<u8> = m.faces.iter().flatten().flat_map(|i| i.to_le_bytes()).collect();
            let pv = view(&mut root, &mut bin, &pos, Some(json::buffer::Target::ArrayBuffer));
            let nv = view(&mut root, &mut bin, &nrm, Some(json::buffer::Target::ArrayBuffer));
            let iv = view(&mut root, &mut bin, &idx, Some(json::buffer::Target::ElementArrayBuffer));
            use json::accessor::{ComponentType as C, Type as T};
            let pa = accessor(&mut root, pv, m.vertices.len(), C::F32, T::Vec3, m.bounds());
            let na = accessor(&mut root, nv, m.vertices.len(), C::F32, T::Vec3, None);
            let ia = accessor(&mut root, iv, m.faces.len() * 3, C::U32, T::Scalar, None);
            let blend = part.color[3] < 1.0;
            let material = root.push(json::Material {
                name: Some(part.name.clone()),
                alpha_mode: Valid(if blend {
                    json::material::AlphaMode::Blend
                } else {
                    json::material::AlphaMode::Opaque
                }),
                // Reconstructions may be open; showing back faces beats seeing through them.
                double_sided: true,
                pbr_metallic_roughness: json::material::PbrMetallicRoughness {
                    base_color_factor: json::material::PbrBaseColorFactor(part.color),
                    metallic_factor: json::material::StrengthFactor(0.0),
                    roughness_factor: json::material::StrengthFactor(0.8),
                    ..Default::default()
                },
                ..Default::default()
            });
            let mut attributes = std::collections::BTreeMap::new();
            attributes.insert(Valid(json::mesh::Semantic::Positions), pa);
            attributes.insert(Valid(json::mesh::Semantic::Normals), na);
            Some(root.push(json::Mesh {
                name: Some(part.name.clone()),
                primitives: vec![json::mesh::Primitive {
                    attributes,
                    indices: Some(ia),
                    material: Some(material),
                    mode: Valid(json::mesh::Mode::Triangles),
                    targets: None,
                    extensions: Default::default(),
                    extras: Default::default(),
                }],
                weights: None,
                extensions: Default::default(),
                extras: Default::default(),
            }))
        };
        let q = rotation_quat(&part.local.rot, &part.name)?;
        nodes.push(json::Node {
            name: Some(part.name.clone()),
            mesh,
            rotation: Some(json::scene::UnitQuaternion(q.to_array())),
            translation: Some(part.local.trans.to_array()),
            ..Default::default()
        });
    }
    for (i, part) in parts.iter().enumerate() {
        if let Some(p) = part.parent {
            nodes[p].children.get_or_insert_with(Vec::new).push(json::Index::new(i as u32));
        }
    }
    let roots = (0..parts.len()).filter(|&i| parts[i].parent.is_none()).map(|i| json::Index::new(i as u32)).collect();
    root.nodes = nodes;
    for anim in animations {
        use json::accessor::{ComponentType as C, Type as T};
        let bytes = |v: &mut dyn Iterator<Item = f32>| v.flat_map(f32::to_le_bytes).collect::<Vec<u8>>();
        let tv = view(&mut root, &mut bin, &bytes(&mut anim.times.iter().copied()), None);
        let input = root.push(json::Accessor {
            buffer_view: Some(tv),
            byte_offset: Some(USize64(0)),
            count: USize64::from(anim.times.len()),
            component_type: Valid(json::accessor::GenericComponentType(C::F32)),
            type_: Valid(T::Scalar),
            // glTF requires the bounds of an animation's input.
            min: Some(json::Value::from(vec![anim.times[0]])),
            max: Some(json::Value::from(vec![anim.times[anim.times.len() - 1]])),
            name: None,
            normalized: false,
            sparse: None,
            extensions: Default::default(),
            extras: Default::default(),
        });
        let mut channels = Vec::new();
        let mut samplers = Vec::new();
        for track in &anim.tracks {
            let mut add = |root: &mut json::Root, bin: &mut Vec<u8>, data: Vec<u8>, ty: T, path: json::animation::Property| {
                let ov = view(root, bin, &data, None);
                let output = accessor(root, ov, anim.times.len(), C::F32, ty, None);
                samplers.push(json::animation::Sampler {
                    input,
                    interpolation: Valid(json::animation::Interpolation::Linear),
                    output,
                    extensions: Default::default(),
                    extras: Default::default(),
                });
                channels.push(json::animation::Channel {
                    sampler: json::Index::new(samplers.len() as u32 - 1),
                    target: json::animation::Target {
                        node: json::Index::new(track.node as u32),
                        path: Valid(path),
                        extensions: Default::default(),
                        extras: Default::default(),
                    },
                    extensions: Default::default(),
                    extras: Default::default(),
                });
            };
            let r = bytes(&mut track.rotations.iter().flat_map(|q| q.to_array()));
            add(&mut root, &mut bin, r, T::Vec4, json::animation::Property::Rotation);
            let t = bytes(&mut track.translations.iter().flat_map(|v| v.to_array()));
            add(&mut root, &mut bin, t, T::Vec3, json::animation::Property::Translation);
        }
        root.animations.push(json::Animation {
            name: Some(anim.name.clone()),
            channels,
            samplers,
            extensions: Default::default(),
            extras: Default::default(),
        });
    }
    if !parts.is_empty() {
        // A scene must list at least one node; with no parts the file simply has no scene.
        let scene = root.push(json::Scene {
            name: None,
            nodes: roots,
            extensions: Default::default(),
            extras: Default::default(),
        });
        root.scene = Some(scene);
    }
    if !bin.is_empty() {
        // The only buffer, stored in the BIN chunk (no uri).
        root.buffers.push(json::Buffer {
            byte_length: USize64::from(bin.len()),
            name: None,
            uri: None,
            extensions: Default::default(),
            extras: Default::default(),
        });
    }

    let mut json_bytes = json::serialize::to_vec(&root)
        .map_err(|e| GeomError::Invalid(format!("GLB: serialising the glTF JSON failed: {e}")))?;
    pad_to_4(&mut json_bytes, b' ');
    pad_to_4(&mut bin, 0);
    let total = 12 + 8 + json_bytes.len() + if bin.is_empty() { 0 } else { 8 + bin.len() };
    let total = u32::try_from(total)
        .map_err(|_| GeomError::Invalid(format!("GLB: {total} bytes exceed the 4 GiB format limit")))?;
    write_atomic(path, |w| {
        w.write_all(b"glTF")?;
        w.write_all(&2u32.to_le_bytes())?;
        w.write_all(&total.to_le_bytes())?;
        w.write_all(&(json_bytes.len() as u32).to_le_bytes())?;
        w.write_all(b"JSON")?;
        w.write_all(&json_bytes)?;
        if !bin.is_empty() {
            w.write_all(&(bin.len() as u32).to_le_bytes())?;
            w.write_all(b"BIN\0")?;
            w.write_all(&bin)?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::fixtures::{box_mesh, icosphere};

    fn cube() -> TriMesh {
        box_mesh(Vec3::new(0.1, 0.2, 0.3), Vec3::new(0.5, 0.25, 1.0))
    }

    #[test]
    fn ply_mesh_round_trip_with_colors() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.ply");
        let mesh = icosphere(Vec3::new(0.5, -1.0, 2.0), 0.3, 1);
        let colors: Vec<[u8; 3]> = (0..mesh.vertices.len()).map(|i| [i as u8, 7, 200]).collect();
        write_ply(&path, &mesh, Some(&colors)).unwrap();
        let head = std::fs::read(&path).unwrap();
        let end = head.windows(10).position(|w| w == b"end_header").unwrap();
        let text = String::from_utf8_lossy(&head[..end]);
        assert!(text.contains("format binary_little_endian 1.0"));
        assert!(text.contains("property uchar red") && text.contains("property list uchar int vertex_indices"));
        assert_eq!(read_ply(&path).unwrap(), mesh);
        // No temporary file is left behind.
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn ply_point_cloud_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("p.ply");
        let pts: Vec<Vec3> = (0..50).map(|i| Vec3::new(i as f32 * 0.1, -(i as f32), 1e-3 * i as f32)).collect();
        let labels: Vec<u32> = (0..50).map(|i| i % 3).collect();
        write_point_cloud_ply(&path, &pts, None, Some(&labels)).unwrap();
        let (p, l) = read_ply_points(&path).unwrap();
        assert_eq!(p, pts);
        assert_eq!(l.unwrap(), labels);
        write_point_cloud_ply(&path, &pts, Some(&[[1, 2, 3]; 50]), None).unwrap();
        let (p, l) = read_ply_points(&path).unwrap();
        assert_eq!(p, pts);
        assert!(l.is_none());
        // A point cloud is not a mesh.
        let err = read_ply(&path).unwrap_err().to_string();
        assert!(err.contains("p.ply") && err.contains("'face'"), "{err}");
        // Byte for byte what the element writer makes of the same vertices.
        let colours: Vec<[u8; 3]> = (0..50).map(|i| [i as u8, 2, 250]).collect();
        for (c, l) in [(Some(&colours[..]), Some(&labels[..])), (None, None)] {
            write_point_cloud_ply(&path, &pts, c, l).unwrap();
            let other = dir.path().join("q.ply");
            write_ply_elements(&other, vec![vertex_element(&pts, c, l).unwrap()]).unwrap();
            assert_eq!(std::fs::read(&path).unwrap(), std::fs::read(&other).unwrap());
        }
        assert!(write_point_cloud_ply(&path, &pts, Some(&colours[..3]), None).is_err());
    }

    #[test]
    fn ascii_ply_with_quads_and_other_types() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.ply");
        let text = "ply\nformat ascii 1.0\ncomment quad and a pentagon\nelement vertex 6\n\
            property double x\nproperty double y\nproperty double z\nproperty float nx\n\
            element face 2\nproperty list uchar uint vertex_index\nend_header\n\
            0 0 0 1\n1 0 0 1\n1 1 0 1\n0 1 0 1\n0.5 2 0 1\n-1 0.5 0 1\n4 0 1 2 3\n5 0 3 4 5 1\n";
        std::fs::write(&path, text).unwrap();
        let m = read_ply(&path).unwrap();
        assert_eq!(m.vertices.len(), 6);
        assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 5], [0, 5, 1]]);
    }

    fn expect_format_error(path: &Path, contents: &[u8], needle: &str) {
        std::fs::write(path, contents).unwrap();
        let err = read_ply(path).unwrap_err();
        let msg = err.to_string();
        assert!(matches!(err, GeomError::Format { .. }), "{msg}");
        assert!(msg.contains(&path.display().to_string()), "error names the file: {msg}");
        assert!(msg.contains(needle), "'{needle}' not in: {msg}");
    }

    #[test]
    fn ply_errors_name_the_file_and_the_fault() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.ply");
        let hdr = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
        expect_format_error(&path, format!("{hdr}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").as_bytes(), "vertex 7");
        expect_format_error(&path, format!("{hdr}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").as_bytes(), "vertex -1");
        expect_format_error(
            &path,
            format!(
                "{hdr}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n"
            )
            .as_bytes(),
            "at least 3",
        );
        expect_format_error(
            &path,
            format!("{hdr}element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n")
                .as_bytes(),
            "truncated",
        );
        expect_format_error(&path, format!("{hdr}end_header\n0 0 0\n1 0 0\n0 1 0\n").as_bytes(), "'face'");
        expect_format_error(
            &path,
            b"ply\nformat ascii 1.0\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n",
            "'vertex'",
        );
        expect_format_error(
            &path,
            b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n",
            "'z'",
        );
        expect_format_error(&path, b"not a ply at all\n", "malformed");
        // Counts far beyond the file are refused before anything is read or allocated.
        let huge = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty float x\n\
            property float y\nproperty float z\nend_header\n";
        expect_format_error(&path, format!("{huge}0123456789").as_bytes(), "need at least 12000000000000 bytes");
        let empty = "ply\nformat binary_little_endian 1.0\nelement junk 18446744073709551615\nend_header\n";
        expect_format_error(&path, empty.as_bytes(), "no property");
        // A binary file cut short.
        write_ply(&path, &cube(), None).unwrap();
        let mut bytes = std::fs::read(&path).unwrap();
        bytes.truncate(bytes.len() - 10);
        expect_format_error(&path, &bytes, "truncated");
        // Missing file: an I/O error with the path.
        let missing = dir.path().join("missing.ply");
        let err = read_ply(&missing).unwrap_err();
        assert!(matches!(err, GeomError::Io { .. }) && err.to_string().contains("missing.ply"));
    }

    #[test]
    fn writers_reject_bad_input_and_leave_the_target_alone() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("keep.ply");
        std::fs::write(&path, b"old").unwrap();
        let mesh = cube();
        assert!(write_ply(&path, &mesh, Some(&[[0, 0, 0]])).is_err());
        let broken = TriMesh::new(mesh.vertices.clone(), vec![[0, 1, 99]]);
        assert!(write_ply(&path, &broken, None).is_err());
        assert!(write_obj(&path, &broken).is_err());
        assert!(write_point_cloud_ply(&path, &[Vec3::NAN], None, None).is_err());
        assert!(write_point_cloud_ply(&path, &[Vec3::ZERO], None, Some(&[u32::MAX])).is_err());
        // Writing into a directory that does not exist fails with an I/O error.
        assert!(matches!(write_ply(dir.path().join("no/such/dir.ply"), &mesh, None), Err(GeomError::Io { .. })));
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }

    #[test]
    fn obj_round_trip_and_merge() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("m.obj");
        let mesh = icosphere(Vec3::new(0.1, 0.2, -0.3), 0.7, 1);
        write_obj(&path, &mesh).unwrap();
        // tobj renumbers vertices in order of first use, so compare the triangles themselves.
        let back = read_obj(&path).unwrap();
        assert_eq!(back.vertices.len(), mesh.vertices.len());
        assert_eq!(back.faces.len(), mesh.faces.len());
        for i in 0..mesh.faces.len() {
            assert_eq!(back.triangle(i), mesh.triangle(i), "face {i}");
        }
        // Two objects, a quad, normals and texture coordinates, a missing material library.
        let text = "mtllib nowhere.mtl\no a\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n\
            usemtl x\nf 1/1/1 2/1/1 3/1/1 4/1/1\no b\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf -3 -2 -1\n";
        std::fs::write(&path, text).unwrap();
        let m = read_obj(&path).unwrap();
        assert_eq!(m.faces.len(), 3);
        assert_eq!(m.vertices.len(), 7);
        assert!((m.area() - 1.5).abs() < 1e-6);
        m.validate().unwrap();
        // Errors.
        std::fs::write(&path, "v 0 0 0\nv 1 0 0\nf 1 2 9\n").unwrap();
        let err = read_obj(&path).unwrap_err().to_string();
        assert!(err.contains("m.obj"), "{err}");
        assert!(matches!(read_obj(dir.path().join("none.obj")), Err(GeomError::Io { .. })));
    }

    #[test]
    fn glb_round_trip_with_hierarchy() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("scene.glb");
        let lid_pose = Pose::rotation_about_line(Vec3::new(0.0, 0.1, -0.2), Vec3::X, 0.8);
        let parts = vec![
            GlbNode {
                name: "base".into(),
                mesh: cube(),
                color: [0.8, 0.2, 0.2, 1.0],
                parent: None,
                local: Pose::from_translation(Vec3::new(0.0, 0.0, 1.0)),
            },
            GlbNode {
                name: "lid".into(),
                mesh: icosphere(Vec3::ZERO, 0.2, 1),
                color: [0.2, 0.8, 0.2, 0.5],
                parent: Some(0),
                local: lid_pose,
            },
            GlbNode {
                name: "empty".into(),
                mesh: TriMesh::default(),
                color: [1.0; 4],
                parent: Some(1),
                local: Pose::IDENTITY,
            },
            GlbNode {
                name: "other".into(),
                mesh: box_mesh(Vec3::ZERO, Vec3::ONE),
                color: [0.0, 0.0, 1.0, 1.0],
                parent: None,
                local: Pose::IDENTITY,
            },
        ];
        write_glb(&path, &parts).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[..4], b"glTF");
        assert_eq!(bytes.len() % 4, 0);
        assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize, bytes.len());
        let json_len = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
        assert_eq!(json_len % 4, 0);
        assert_eq!(&bytes[20 + json_len + 4..20 + json_len + 8], b"BIN\0");

        let (doc, buffers, _) = gltf::import(&path).unwrap();
        let nodes: Vec<_> = doc.nodes().collect();
        assert_eq!(nodes.len(), 4);
        let names: Vec<_> = nodes.iter().map(|n| n.name().unwrap().to_string()).collect();
        assert_eq!(names, ["base", "lid", "empty", "other"]);
        let scene = doc.default_scene().unwrap();
        assert_eq!(scene.nodes().map(|n| n.index()).collect::<Vec<_>>(), [0, 3]);
        assert_eq!(nodes[0].children().map(|n| n.index()).collect::<Vec<_>>(), [1]);
        assert_eq!(nodes[1].children().map(|n| n.index()).collect::<Vec<_>>(), [2]);
        assert!(nodes[2].mesh().is_none());
        for (node, part) in nodes.iter().zip(&parts) {
            let (t, r, s) = node.transform().decomposed();
            assert!((Vec3::from_array(t) - part.local.trans).length() < 1e-6);
            let rot = Mat3::from_quat(Quat::from_array(r));
            assert!((rot - part.local.rot).abs_diff_eq(Mat3::ZERO, 1e-5), "rotation of {}", part.name);
            assert_eq!(s, [1.0; 3]);
            let Some(mesh) = node.mesh() else { continue };
            let prim = mesh.primitives().next().unwrap();
            let reader = prim.reader(|b| Some(&buffers[b.index()]));
            let pos: Vec<[f32; 3]> = reader.read_positions().unwrap().collect();
            assert_eq!(pos.len(), part.mesh.vertices.len(), "vertex count of {}", part.name);
            assert_eq!(Vec3::from_array(pos[5]), part.mesh.vertices[5]);
            assert_eq!(reader.read_normals().unwrap().count(), pos.len());
            let idx: Vec<u32> = reader.read_indices().unwrap().into_u32().collect();
            assert_eq!(idx.len(), part.mesh.faces.len() * 3);
            let bb = prim.bounding_box();
            let (lo, hi) = part.mesh.bounds().unwrap();
            assert_eq!((Vec3::from_array(bb.min), Vec3::from_array(bb.max)), (lo, hi));
            let mat = prim.material();
            assert_eq!(mat.pbr_metallic_roughness().base_color_factor(), part.color);
        }
    }

    /// An animation written and read back with the gltf crate: its times, both channels of its
    /// node, their keyframes; bad animations are refused.
    #[test]
    fn glb_animation_round_trip() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("anim.glb");
        let node = |name: &str, parent| GlbNode { name: name.into(), mesh: cube(), color: [0.5; 4], parent, local: Pose::IDENTITY };
        let parts = vec![node("base", None), node("lid", Some(0))];
        let rotations: Vec<Quat> = (0..3).map(|i| Quat::from_rotation_x(0.5 * i as f32)).collect();
        let translations = vec![Vec3::ZERO, Vec3::Y * 0.1, Vec3::Y * 0.2];
        let anim = GlbAnimation {
            name: "hinge".into(),
            times: vec![0.0, 1.0, 2.0],
            tracks: vec![GlbTrack { node: 1, rotations: rotations.clone(), translations: translations.clone() }],
        };
        write_animated_glb(&path, &parts, std::slice::from_ref(&anim)).unwrap();
        let (doc, buffers, _) = gltf::import(&path).unwrap();
        let a = doc.animations().next().unwrap();
        assert_eq!((a.name(), doc.animations().count()), (Some("hinge"), 1));
        let mut paths = Vec::new();
        for ch in a.channels() {
            assert_eq!(ch.target().node().index(), 1);
            let reader = ch.reader(|b| Some(&buffers[b.index()]));
            assert_eq!(reader.read_inputs().unwrap().collect::<Vec<_>>(), anim.times);
            match reader.read_outputs().unwrap() {
                gltf::animation::util::ReadOutputs::Rotations(r) => {
                    let r: Vec<Quat> = r.into_f32().map(Quat::from_array).collect();
                    assert_eq!(r, rotations);
                    paths.push("rotation");
                }
                gltf::animation::util::ReadOutputs::Translations(t) => {
                    assert_eq!(t.map(Vec3::from_array).collect::<Vec<_>>(), translations);
                    paths.push("translation");
                }
                _ => panic!("unexpected channel"),
            }
        }
        paths.sort();
        assert_eq!(paths, ["rotation", "translation"]);

        let bad = |f: &dyn Fn(&mut GlbAnimation)| {
            let mut a = anim.clone();
            f(&mut a);
            write_animated_glb(dir.path().join("bad.glb"), &parts, &[a]).unwrap_err().to_string()
        };
        assert!(bad(&|a| a.times[2] = 0.5).contains("increasing"));
        assert!(bad(&|a| a.tracks[0].node = 2).contains("out of range"));
        assert!(bad(&|a| { a.tracks[0].translations.pop(); }).contains("keyframes"));
        assert!(bad(&|a| a.tracks[0].rotations[0] = Quat::from_xyzw(0.0, 0.0, 0.0, 2.0)).contains("unit"));
    }

    #[test]
    fn glb_rejects_bad_parts() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("bad.glb");
        let part = |parent, color: [f32; 4], rot: Mat3| GlbNode {
            name: "p".into(),
            mesh: cube(),
            color,
            parent,
            local: Pose::new(rot, Vec3::ZERO),
        };
        let ok = [1.0; 4];
        assert!(write_glb(&path, &[part(Some(3), ok, Mat3::IDENTITY)]).is_err());
        assert!(write_glb(&path, &[part(Some(1), ok, Mat3::IDENTITY), part(Some(0), ok, Mat3::IDENTITY)]).is_err());
        assert!(write_glb(&path, &[part(Some(0), ok, Mat3::IDENTITY)]).is_err());
        assert!(write_glb(&path, &[part(None, [2.0, 0.0, 0.0, 1.0], Mat3::IDENTITY)]).is_err());
        assert!(write_glb(&path, &[part(None, ok, Mat3::from_diagonal(Vec3::splat(2.0)))]).is_err());
        assert!(!path.exists());
        // An empty scene is still a valid file.
        write_glb(&path, &[]).unwrap();
        gltf::Gltf::open(&path).unwrap();
    }
}
