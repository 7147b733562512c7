//! URDF import: a PartNet-Mobility object (URDF + OBJ meshes) as an [`ArticulatedObject`].
//!
//! What the importer does, in order:
//! 1. Parses the URDF with `urdf-rs`. PartNet-Mobility writes `<limit lower=".." upper=".."/>`
//!    without the `velocity` attribute that URDF (and urdf-rs) require; the importer adds
//!    `velocity="0"` to such `<limit>` tags before parsing (velocity is never used here).
//! 2. Checks the link tree: one root link, every link the child of at most one joint, every
//!    joint naming defined links, no cycle. `floating`, `planar` and `spherical` joints are
//!    refused (the model knows one-degree-of-freedom joints only); `continuous` joints become
//!    revolute joints with limits `[-pi, pi]`; `mimic` tags are ignored (each joint stays free).
//! 3. Merges links connected by `fixed` joints into one rigid part. The group holding the URDF
//!    root link is part 0 (the base); every other group starts at a movable joint; parts are
//!    numbered in breadth-first order from the root, so parents precede children.
//! 4. Computes each link's rest transform by chaining joint `<origin>`s (xyz, then URDF's rpy:
//!    `R = Rz(yaw) Ry(pitch) Rx(roll)`) and expresses everything in the **canonical frame**: the
//!    frame of the first link (breadth-first from the root) of the root group that carries
//!    geometry. For PartNet-Mobility this skips the empty `base` link and picks the body
//!    (`link_3` for 45940), whose frame is PartNet's native one (+y up, +z towards the front),
//!    matching the canonical frame of docs/design.md "Conventions". A joint's axis point `l` is
//!    its child link's origin and its direction `d` the URDF axis (given in the child link's
//!    frame) rotated into the canonical frame, both at the zero state.
//! 5. Loads every `<visual>` (meshes relative to the URDF's directory, `package://name/` and
//!    `file://` prefixes stripped; `box`, `cylinder`, `sphere`, `capsule` tessellated), applies
//!    the mesh `scale`, the visual `<origin>` and the link's canonical transform, and merges a
//!    part's visuals into one mesh. `<collision>` elements are ignored.
//! 6. Cleans each part's triangle soup (PartNet meshes are double-sided sheets, open boxes and
//!    planes): welds coincident vertices, drops degenerate triangles and duplicates (a face and
//!    its reversed twin keep one copy), makes orientations consistent across manifold edges,
//!    and turns each connected piece outward: closed pieces by their signed volume, open ones by
//!    a ray vote (the side of the sheet from which more rays escape the part is outside).
//! 7. The object's scale is the largest distance from the canonical origin of any vertex over a
//!    sweep of joint states (up to 9 values per revolute joint and 3 per prismatic one, all
//!    combinations, fewer values when the combinations pass [`MAX_SWEEP_STATES`]) times
//!    [`SCALE_MARGIN`].

use crate::error::{DataError, Result};
use crate::object::{ArticulatedObject, Part};
use glam::{DMat3, DVec3, Vec3};
use kinediff_geom::{Joint, JointKind, KinematicTree, Pose, Primitive, TriMesh};
use rayon::prelude::*;
use serde_json::json;
use std::collections::{HashMap, VecDeque};
use std::path::{Path, PathBuf};

/// Most joint-state combinations swept to find the object's scale.
pub const MAX_SWEEP_STATES: usize = 1024;
/// Margin of the object's scale over its farthest vertex.
pub const SCALE_MARGIN: f32 = 1.05;

/// Loads a URDF (PartNet-Mobility layout) as an articulated object in its canonical frame (see
/// the module documentation for the frame and part conventions). `category` defaults to
/// `"urdf:<robot name>"`. `params` records the source path, the robot name, the canonical link,
/// each part's links, mesh and triangle counts, and the clean-up statistics.
pub fn load_urdf(path: &Path, category: Option<&str>) -> Result<ArticulatedObject> {
    let text = std::fs::read_to_string(path).map_err(|e| DataError::io(path, e))?;
    check_xml_depth(&text).map_err(|e| DataError::format(path, e))?;
    let robot = urdf_rs::read_from_string(&add_missing_limit_velocity(&text))
        .map_err(|e| DataError::format(path, format!("not a valid URDF: {e}")))?;
    let base_dir = path.parent().unwrap_or(Path::new("."));
    let tree = LinkTree::resolve(&robot, path)?;

    // Meshes of each part, in the canonical frame.
    let n_parts = tree.groups.len();
    let mut soups = vec![TriMesh::default(); n_parts];
    let mut mesh_counts = vec![0usize; n_parts];
    for &li in &tree.order {
        let link = &robot.links[li];
        let to_canonical = tree.canonical[li];
        for visual in &link.visual {
            let local = visual_mesh(&visual.geometry, base_dir, &link.name, path)?;
            let pose = to_canonical.mul(&DPose::from_urdf(&visual.origin));
            let g = tree.group[li];
            soups[g].append(&pose.apply_mesh(&local));
            mesh_counts[g] += 1;
        }
    }

    let mut joints = Vec::with_capacity(n_parts.saturating_sub(1));
    for (g, group) in tree.groups.iter().enumerate().skip(1) {
        let ji = group.joint.expect("every non-root group starts at a movable joint");
        joints.push(tree.canonical_joint(&robot.joints[ji], g, path)?);
    }
    let ktree = KinematicTree::new(n_parts, joints).map_err(|e| DataError::format(path, e.to_string()))?;

    // Clean every part's soup, then build the parts (the SDF structures) in parallel.
    let names: Vec<String> = tree.groups.iter().map(|g| robot.links[g.name_link].name.clone()).collect();
    let mut cleaned = Vec::with_capacity(n_parts);
    let mut stats = Vec::with_capacity(n_parts);
    for (g, soup) in soups.iter().enumerate() {
        let (mesh, s) = clean_soup(soup);
        if mesh.is_empty() {
            let links: Vec<&str> = tree.groups[g].links.iter().map(|&l| robot.links[l].name.as_str()).collect();
            return Err(DataError::format(
                path,
                format!("part '{}' (links {}) has no usable geometry", names[g], links.join(", ")),
            ));
        }
        cleaned.push(mesh);
        stats.push(s);
    }
    let scale = sweep_scale(&ktree, &cleaned) * SCALE_MARGIN;
    let parts = cleaned
        .into_par_iter()
        .zip(names.par_iter())
        .map(|(mesh, name)| Part::from_mesh(name.clone(), mesh))
        .collect::<Result<Vec<_>>>()
        .map_err(|e| DataError::format(path, e.to_string()))?;

    let part_params: Vec<serde_json::Value> = tree
        .groups
        .iter()
        .enumerate()
        .map(|(g, group)| {
            json!({
                "name": names[g],
                "links": group.links.iter().map(|&l| robot.links[l].name.clone()).collect::<Vec<_>>(),
                "meshes": mesh_counts[g],
                "triangles": parts[g].rest_mesh().faces.len(),
                "cleanup": stats[g].to_json(),
            })
        })
        .collect();
    let params = json!({
        "source": path.display().to_string(),
        "robot": robot.name,
        "root_link": robot.links[tree.order[0]].name,
        "canonical_link": robot.links[tree.canonical_link].name,
        "parts": part_params,
        "joints": ktree.joints.iter().map(|j| j.name.clone()).collect::<Vec<_>>(),
        "meshes": mesh_counts.iter().sum::<usize>(),
    });
    let category = category.map(str::to_string).unwrap_or_else(|| format!("urdf:{}", robot.name));
    ArticulatedObject::new(&category, params, parts, ktree, scale)
}

/// URDF's fixed-axis roll-pitch-yaw rotation `R = Rz(yaw) Ry(pitch) Rx(roll)`.
pub fn urdf_rpy_rotation([roll, pitch, yaw]: [f64; 3]) -> DMat3 {
    DMat3::from_rotation_z(yaw) * DMat3::from_rotation_y(pitch) * DMat3::from_rotation_x(roll)
}

/// The file a URDF mesh `filename` names, relative to the URDF's directory `base_dir`:
/// `file://` is stripped, `package://<name>/rest` resolves to `base_dir/rest`, absolute paths are
/// kept.
pub fn resolve_mesh_path(base_dir: &Path, filename: &str) -> PathBuf {
    let name = filename.strip_prefix("file://").unwrap_or(filename);
    let name = match name.strip_prefix("package://") {
        Some(rest) => rest.split_once('/').map_or(rest, |(_, tail)| tail),
        None => name,
    };
    let p = Path::new(name);
    if p.is_absolute() { p.to_path_buf() } else { base_dir.join(p) }
}

/// Deepest element nesting accepted (a URDF needs five: robot, link, visual, geometry, mesh).
pub const MAX_XML_DEPTH: usize = 64;

/// Refuses XML nested deeper than [`MAX_XML_DEPTH`] before it is parsed: urdf-rs's XML tree
/// parser takes time quadratic in the depth (200 000 nested tags: minutes) and recurses over it.
/// A cheap scan: comments, declarations and quoted attribute values are skipped.
fn check_xml_depth(text: &str) -> std::result::Result<(), String> {
    let b = text.as_bytes();
    let (mut i, mut depth) = (0usize, 0usize);
    let find = |from: usize, pat: &[u8]| b[from..].windows(pat.len()).position(|w| w == pat).map(|p| from + p + pat.len());
    while let Some(p) = b[i..].iter().position(|&c| c == b'<') {
        let at = i + p;
        let rest = &b[at + 1..];
        if rest.starts_with(b"!--") {
            i = find(at, b"-->").unwrap_or(b.len());
        } else if rest.starts_with(b"![CDATA[") {
            i = find(at, b"]]>").unwrap_or(b.len());
        } else if rest.first().is_some_and(|c| *c == b'!' || *c == b'?') {
            i = find(at, b">").unwrap_or(b.len());
        } else if rest.first() == Some(&b'/') {
            depth = depth.saturating_sub(1);
            i = find(at, b">").unwrap_or(b.len());
        } else {
            // An opening tag: find its end outside quoted attribute values.
            let (mut j, mut quote) = (at + 1, None);
            while j < b.len() {
                match (quote, b[j]) {
                    (None, b'"' | b'\'') => quote = Some(b[j]),
                    (Some(q), c) if c == q => quote = None,
                    (None, b'>') => break,
                    _ => {}
                }
                j += 1;
            }
            if j >= b.len() || b[j - 1] != b'/' {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    return Err(format!("elements nested more than {MAX_XML_DEPTH} deep (not a URDF)"));
                }
            }
            i = (j + 1).min(b.len());
        }
    }
    Ok(())
}

/// Adds `velocity="0"` to every `<limit ...>` tag that lacks it (PartNet-Mobility omits it, and
/// urdf-rs refuses URDF < 1.2 limits without it).
fn add_missing_limit_velocity(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 64);
    let mut rest = text;
    while let Some(i) = rest.find("<limit") {
        let after = &rest[i + "<limit".len()..];
        let is_tag = after.chars().next().is_some_and(|c| c.is_whitespace() || c == '/' || c == '>');
        let end = after.find('>').unwrap_or(after.len());
        out.push_str(&rest[..i + "<limit".len()]);
        if is_tag && !after[..end].contains("velocity") {
            out.push_str(" velocity=\"0\"");
        }
        rest = after;
    }
    out.push_str(rest);
    out
}

/// A rigid transform in double precision (rest transforms are chained in f64).
#[derive(Clone, Copy, Debug)]
struct DPose {
    rot: DMat3,
    trans: DVec3,
}

impl DPose {
    const IDENTITY: DPose = DPose { rot: DMat3::IDENTITY, trans: DVec3::ZERO };

    fn from_urdf(p: &urdf_rs::Pose) -> Self {
        Self { rot: urdf_rpy_rotation(p.rpy.0), trans: DVec3::from_array(p.xyz.0) }
    }

    fn mul(&self, o: &DPose) -> DPose {
        DPose { rot: self.rot * o.rot, trans: self.rot * o.trans + self.trans }
    }

    fn inverse(&self) -> DPose {
        let rt = self.rot.transpose();
        DPose { rot: rt, trans: -(rt * self.trans) }
    }

    fn apply_mesh(&self, m: &TriMesh) -> TriMesh {
        let vertices = m.vertices.iter().map(|v| (self.rot * v.as_dvec3() + self.trans).as_vec3()).collect();
        TriMesh::new(vertices, m.faces.clone())
    }
}

/// A rigid group of links (connected by fixed joints).
#[derive(Debug)]
struct Group {
    /// Links of the group, breadth-first from its top link.
    links: Vec<usize>,
    /// The movable joint above the group (`None` for the root group).
    joint: Option<usize>,
    /// The link that names the part: the first link carrying geometry, else the top link.
    name_link: usize,
}

/// The URDF's link tree resolved into rigid groups and canonical transforms.
#[derive(Debug)]
struct LinkTree {
    /// Links breadth-first from the root (joints taken in file order).
    order: Vec<usize>,
    /// Group (part index) of every link.
    group: Vec<usize>,
    /// Rigid groups; index = part index.
    groups: Vec<Group>,
    /// Link frame -> canonical frame at the zero joint state, per link.
    canonical: Vec<DPose>,
    /// The link whose frame is the canonical frame.
    canonical_link: usize,
    /// The parent link of every link (`None` for the root).
    parent_link: Vec<Option<usize>>,
}

impl LinkTree {
    fn resolve(robot: &urdf_rs::Robot, path: &Path) -> Result<Self> {
        let n = robot.links.len();
        if n == 0 {
            return Err(DataError::format(path, "the URDF defines no link"));
        }
        let mut index: HashMap<&str, usize> = HashMap::with_capacity(n);
        for (i, l) in robot.links.iter().enumerate() {
            if index.insert(l.name.as_str(), i).is_some() {
                return Err(DataError::format(path, format!("link '{}' is defined twice", l.name)));
            }
        }
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (ji, j) in robot.joints.iter().enumerate() {
            use urdf_rs::JointType as T;
            if matches!(j.joint_type, T::Floating | T::Planar | T::Spherical) {
                return Err(DataError::format(
                    path,
                    format!(
                        "joint '{}' is {}; only revolute, continuous, prismatic and fixed joints are supported",
                        j.name,
                        type_name(&j.joint_type)
                    ),
                ));
            }
            let find = |name: &str, role: &str| {
                index.get(name).copied().ok_or_else(|| {
                    DataError::format(
                        path,
                        format!("joint '{}' names {role} link '{name}', which is not defined", j.name),
                    )
                })
            };
            let p = find(&j.parent.link, "parent")?;
            let c = find(&j.child.link, "child")?;
            if p == c {
                return Err(DataError::format(path, format!("joint '{}' links '{}' to itself", j.name, j.child.link)));
            }
            if let Some(other) = parent_joint[c].replace(ji) {
                return Err(DataError::format(
                    path,
                    format!(
                        "link '{}' is the child of two joints ('{}' and '{}')",
                        j.child.link, robot.joints[other].name, j.name
                    ),
                ));
            }
            children[p].push(ji);
        }
        let roots: Vec<usize> = (0..n).filter(|&i| parent_joint[i].is_none()).collect();
        if roots.len() != 1 {
            let names: Vec<&str> = roots.iter().map(|&i| robot.links[i].name.as_str()).collect();
            return Err(DataError::format(
                path,
                format!("the links must form one tree; found {} root links [{}]", roots.len(), names.join(", ")),
            ));
        }

        // Breadth-first: rest transforms in the root frame and rigid groups.
        let root = roots[0];
        let mut order = Vec::with_capacity(n);
        let mut rest = vec![DPose::IDENTITY; n];
        let mut group = vec![usize::MAX; n];
        let mut groups = vec![Group { links: Vec::new(), joint: None, name_link: root }];
        group[root] = 0;
        let mut queue = VecDeque::from([root]);
        while let Some(l) = queue.pop_front() {
            order.push(l);
            groups[group[l]].links.push(l);
            for &ji in &children[l] {
                let j = &robot.joints[ji];
                let c = index[j.child.link.as_str()];
                rest[c] = rest[l].mul(&DPose::from_urdf(&j.origin));
                group[c] = if j.joint_type == urdf_rs::JointType::Fixed {
                    group[l]
                } else {
                    groups.push(Group { links: Vec::new(), joint: Some(ji), name_link: c });
                    groups.len() - 1
                };
                queue.push_back(c);
            }
        }
        if order.len() != n {
            let lost: Vec<&str> =
                (0..n).filter(|&i| group[i] == usize::MAX).map(|i| robot.links[i].name.as_str()).collect();
            return Err(DataError::format(
                path,
                format!("links [{}] are not connected to the root (a joint cycle)", lost.join(", ")),
            ));
        }
        for g in &mut groups {
            if let Some(&l) = g.links.iter().find(|&&l| !robot.links[l].visual.is_empty()) {
                g.name_link = l;
            }
        }
        let canonical_link = groups[0].name_link;
        let from_root = rest[canonical_link].inverse();
        let canonical = rest.iter().map(|r| from_root.mul(r)).collect();
        let parent_link =
            parent_joint.iter().map(|j| j.map(|ji| index[robot.joints[ji].parent.link.as_str()])).collect();
        Ok(Self { order, group, groups, canonical, canonical_link, parent_link })
    }

    /// The URDF joint `j` (above group `g`) with its parameters in the canonical frame.
    fn canonical_joint(&self, j: &urdf_rs::Joint, g: usize, path: &Path) -> Result<Joint> {
        use urdf_rs::JointType as T;
        let bad = |what: String| DataError::format(path, format!("joint '{}': {what}", j.name));
        let axis = DVec3::from_array(j.axis.xyz.0);
        if !axis.is_finite() || axis.length() < 1e-9 {
            return Err(bad(format!("axis {axis} has zero length")));
        }
        let child = self.groups[g].links[0];
        let frame = self.canonical[child];
        let (kind, limits) = match j.joint_type {
            T::Revolute => (JointKind::Revolute, [j.limit.lower, j.limit.upper]),
            T::Continuous => (JointKind::Revolute, [-std::f64::consts::PI, std::f64::consts::PI]),
            T::Prismatic => (JointKind::Prismatic, [j.limit.lower, j.limit.upper]),
            ref other => return Err(bad(format!("a {} joint cannot move a part", type_name(other)))),
        };
        if !limits.iter().all(|v| v.is_finite()) || limits[0] > limits[1] {
            return Err(bad(format!("limits [{}, {}] must be finite with lower <= upper", limits[0], limits[1])));
        }
        Ok(Joint {
            name: j.name.clone(),
            kind,
            parent: self.parent_group(g),
            child: g,
            axis: (frame.rot * axis.normalize()).as_vec3(),
            origin: frame.trans.as_vec3(),
            limits: [limits[0] as f32, limits[1] as f32],
        })
    }

    /// The part holding the parent link of group `g`'s joint.
    fn parent_group(&self, g: usize) -> usize {
        self.parent_link[self.groups[g].links[0]].map_or(0, |l| self.group[l])
    }
}

/// Loads or tessellates one visual's geometry in its own frame.
fn visual_mesh(geometry: &urdf_rs::Geometry, base_dir: &Path, link: &str, urdf: &Path) -> Result<TriMesh> {
    use urdf_rs::Geometry as G;
    let prim = |p: Primitive| Ok(p.mesh());
    match geometry {
        G::Mesh { filename, scale } => {
            let file = resolve_mesh_path(base_dir, filename);
            let fail = |e: String| {
                DataError::format(&file, format!("mesh of link '{link}' (named by {}): {e}", urdf.display()))
            };
            std::fs::metadata(&file).map_err(|e| fail(e.to_string()))?;
            let mut mesh = kinediff_geom::mesh_io::read_obj(&file).map_err(|e| fail(e.to_string()))?;
            if let Some(s) = scale {
                let s = DVec3::from_array(s.0).as_vec3();
                if !s.is_finite() || s.min_element().abs() == 0.0 {
                    return Err(fail(format!("unusable mesh scale {s}")));
                }
                for v in &mut mesh.vertices {
                    *v *= s;
                }
                if s.x * s.y * s.z < 0.0 {
                    for f in &mut mesh.faces {
                        f.swap(1, 2);
                    }
                }
            }
            Ok(mesh)
        }
        G::Box { size } => {
            let half = DVec3::from_array(size.0).as_vec3() * 0.5;
            checked(Primitive::Cuboid { half, round: 0.0 }, link, urdf).and_then(prim)
        }
        G::Cylinder { radius, length } => {
            checked(Primitive::Cylinder { radius: *radius as f32, half_height: *length as f32 * 0.5 }, link, urdf)
                .and_then(prim)
        }
        G::Capsule { radius, length } => {
            checked(Primitive::Capsule { half_length: *length as f32 * 0.5, radius: *radius as f32 }, link, urdf)
                .and_then(prim)
        }
        G::Sphere { radius } => {
            // A capsule of zero length; its zero-height band is dropped by the clean-up.
            checked(Primitive::Capsule { half_length: 1.0, radius: *radius as f32 }, link, urdf)?;
            Ok(Primitive::Capsule { half_length: 0.0, radius: *radius as f32 }.mesh())
        }
    }
}

fn type_name(t: &urdf_rs::JointType) -> &'static str {
    use urdf_rs::JointType as T;
    match t {
        T::Revolute => "revolute",
        T::Continuous => "continuous",
        T::Prismatic => "prismatic",
        T::Fixed => "fixed",
        T::Floating => "floating",
        T::Planar => "planar",
        T::Spherical => "spherical",
    }
}

fn checked(p: Primitive, link: &str, urdf: &Path) -> Result<Primitive> {
    p.validate().map_err(|e| DataError::format(urdf, format!("link '{link}': {e}")))?;
    Ok(p)
}

/// What [`clean_soup`] changed.
#[derive(Clone, Copy, Debug, Default)]
struct CleanStats {
    welded: usize,
    degenerate: usize,
    duplicate: usize,
    pieces: usize,
    closed_pieces: usize,
    flipped_pieces: usize,
}

impl CleanStats {
    fn to_json(self) -> serde_json::Value {
        json!({
            "welded_vertices": self.welded,
            "degenerate_triangles": self.degenerate,
            "duplicate_triangles": self.duplicate,
            "pieces": self.pieces,
            "closed_pieces": self.closed_pieces,
            "flipped_pieces": self.flipped_pieces,
        })
    }
}

/// Welds vertices, drops degenerate and duplicate triangles and orients every piece outward.
fn clean_soup(soup: &TriMesh) -> (TriMesh, CleanStats) {
    let mut stats = CleanStats::default();
    let Some((lo, hi)) = soup.bounds() else { return (TriMesh::default(), stats) };
    let extent = (hi - lo).max_element().max(1e-6);
    // Weld on a grid of 1e-6 of the extent (coincident vertices of a soup are exactly equal or
    // rounding apart).
    let cell = 1e-6 * extent;
    let mut weld: HashMap<[i64; 3], u32> = HashMap::with_capacity(soup.vertices.len());
    let mut vertices = Vec::with_capacity(soup.vertices.len());
    let remap: Vec<u32> = soup
        .vertices
        .iter()
        .map(|v| {
            let key = ((*v - lo) / cell).round().as_i64vec3().to_array();
            *weld.entry(key).or_insert_with(|| {
                vertices.push(*v);
                (vertices.len() - 1) as u32
            })
        })
        .collect();
    stats.welded = soup.vertices.len() - vertices.len();
    let min_cross = (1e-7 * extent) * (1e-7 * extent);
    let mut seen: HashMap<[u32; 3], ()> = HashMap::with_capacity(soup.faces.len());
    let mut faces = Vec::with_capacity(soup.faces.len());
    for f in &soup.faces {
        let t = [remap[f[0] as usize], remap[f[1] as usize], remap[f[2] as usize]];
        let [a, b, c] = t.map(|i| vertices[i as usize]);
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || (b - a).cross(c - a).length() <= min_cross {
            stats.degenerate += 1;
            continue;
        }
        let mut key = t;
        key.sort_unstable();
        if seen.insert(key, ()).is_some() {
            stats.duplicate += 1;
            continue;
        }
        faces.push(t);
    }
    // Drop unused vertices.
    let mut used = vec![u32::MAX; vertices.len()];
    let mut kept = Vec::new();
    for f in &mut faces {
        for i in f.iter_mut() {
            if used[*i as usize] == u32::MAX {
                used[*i as usize] = kept.len() as u32;
                kept.push(vertices[*i as usize]);
            }
            *i = used[*i as usize];
        }
    }
    let mut mesh = TriMesh::new(kept, faces);
    orient_outward(&mut mesh, &mut stats);
    (mesh, stats)
}

/// Makes orientations consistent across manifold edges, then turns each connected piece so that
/// its normals point outward: closed pieces by their signed volume, open ones by which side of
/// the sheet more rays escape from.
fn orient_outward(mesh: &mut TriMesh, stats: &mut CleanStats) {
    let nf = mesh.faces.len();
    if nf == 0 {
        return;
    }
    let key = |a: u32, b: u32| if a < b { (a, b) } else { (b, a) };
    let mut edges: HashMap<(u32, u32), Vec<u32>> = HashMap::with_capacity(nf * 2);
    for (fi, f) in mesh.faces.iter().enumerate() {
        for k in 0..3 {
            edges.entry(key(f[k], f[(k + 1) % 3])).or_default().push(fi as u32);
        }
    }
    let has_directed = |f: &[u32; 3], a: u32, b: u32| (0..3).any(|k| f[k] == a && f[(k + 1) % 3] == b);

    // Consistent orientation by flood fill across edges shared by exactly two faces.
    let mut piece = vec![u32::MAX; nf];
    let mut flip = vec![false; nf];
    let mut pieces: Vec<Vec<u32>> = Vec::new();
    for seed in 0..nf {
        if piece[seed] != u32::MAX {
            continue;
        }
        let id = pieces.len() as u32;
        piece[seed] = id;
        let mut members = Vec::new();
        let mut stack = vec![seed as u32];
        while let Some(f) = stack.pop() {
            members.push(f);
            let t = oriented(mesh.faces[f as usize], flip[f as usize]);
            for k in 0..3 {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                let list = &edges[&key(a, b)];
                if list.len() != 2 {
                    continue;
                }
                let g = if list[0] == f { list[1] } else { list[0] };
                if piece[g as usize] == u32::MAX {
                    piece[g as usize] = id;
                    // A consistent neighbour runs the shared edge as b -> a.
                    flip[g as usize] = has_directed(&mesh.faces[g as usize], a, b);
                    stack.push(g);
                }
            }
        }
        pieces.push(members);
    }
    for (f, fl) in mesh.faces.iter_mut().zip(&flip) {
        *f = oriented(*f, *fl);
    }
    stats.pieces = pieces.len();

    // The whole part, for the ray vote of open pieces.
    let caster = kinediff_geom::raycast::MeshRaycaster::new(mesh).ok();
    let (lo, hi) = mesh.bounds().unwrap_or_default();
    let offset = 1e-5 * (hi - lo).length().max(1e-3);
    // (closed, outward) per piece; the pieces are independent, so vote in parallel.
    let verdicts: Vec<(bool, bool)> = pieces
        .par_iter()
        .map(|members| {
            let closed = members.iter().all(|&f| {
                let t = mesh.faces[f as usize];
                (0..3).all(|k| edges[&key(t[k], t[(k + 1) % 3])].len() == 2)
            });
            let outward = if closed {
                let vol: f64 = members
                    .iter()
                    .map(|&f| {
                        let [a, b, c] = mesh.triangle(f as usize).map(|v| v.as_dvec3());
                        a.dot(b.cross(c))
                    })
                    .sum();
                vol >= 0.0
            } else {
                caster.as_ref().is_none_or(|c| ray_vote(mesh, members, c, offset) >= 0)
            };
            (closed, outward)
        })
        .collect();
    for (members, &(closed, outward)) in pieces.iter().zip(&verdicts) {
        stats.closed_pieces += closed as usize;
        if !outward {
            stats.flipped_pieces += 1;
            for &f in members {
                mesh.faces[f as usize].swap(1, 2);
            }
        }
    }
}

fn oriented(f: [u32; 3], flip: bool) -> [u32; 3] {
    if flip { [f[0], f[2], f[1]] } else { f }
}

/// Escaping rays from the front side minus those from the back side of a piece's largest faces.
fn ray_vote(mesh: &TriMesh, members: &[u32], caster: &kinediff_geom::raycast::MeshRaycaster, offset: f32) -> i64 {
    const FACES: usize = 16;
    let mut by_area: Vec<(f32, u32)> = members.iter().map(|&f| (mesh.face_area(f as usize), f)).collect();
    by_area.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut vote = 0i64;
    for &(_, f) in by_area.iter().take(FACES) {
        let n = mesh.face_normal(f as usize);
        if n == Vec3::ZERO {
            continue;
        }
        let [a, b, c] = mesh.triangle(f as usize);
        let centre = (a + b + c) / 3.0;
        for side in [1.0f32, -1.0] {
            let dir0 = n * side;
            let origin = centre + dir0 * offset;
            let escaped = hemisphere_dirs(dir0).filter(|d| caster.cast(origin, *d, f32::MAX).is_none()).count() as i64;
            vote += if side > 0.0 { escaped } else { -escaped };
        }
    }
    vote
}

/// 17 directions in the hemisphere around the unit vector `n`: `n`, 8 at 45 degrees, 8 at 75.
fn hemisphere_dirs(n: Vec3) -> impl Iterator<Item = Vec3> {
    let (t, b) = n.any_orthonormal_pair();
    std::iter::once(n).chain([45.0f32, 75.0].into_iter().flat_map(move |tilt| {
        let (st, ct) = tilt.to_radians().sin_cos();
        (0..8).map(move |k| {
            let (sp, cp) = (k as f32 * std::f32::consts::FRAC_PI_4 + tilt.to_radians()).sin_cos();
            n * ct + (t * cp + b * sp) * st
        })
    }))
}

/// Largest distance from the canonical origin of any vertex over a sweep of joint states.
fn sweep_scale(tree: &KinematicTree, meshes: &[TriMesh]) -> f32 {
    let mut best = 0.0f32;
    for q in sweep_states(tree) {
        let motions: Vec<Pose> = tree.part_motions_unchecked(&q);
        for (m, mesh) in motions.iter().zip(meshes) {
            for v in &mesh.vertices {
                best = best.max(m.apply(*v).length());
            }
        }
    }
    best
}

/// Joint states of the scale sweep: every combination of up to 9 values per revolute joint and
/// 3 per prismatic one (fewer per joint, then one joint at a time, when there are more than
/// [`MAX_SWEEP_STATES`] combinations).
fn sweep_states(tree: &KinematicTree) -> Vec<Vec<f32>> {
    let values = |revolute_n: usize| -> Vec<Vec<f32>> {
        tree.joints
            .iter()
            .map(|j| {
                let [lo, hi] = j.limits;
                let n = if j.kind == JointKind::Revolute { revolute_n } else { 3 };
                if hi <= lo { vec![lo] } else { (0..n).map(|i| lo + (hi - lo) * i as f32 / (n - 1) as f32).collect() }
            })
            .collect()
    };
    for revolute_n in [9, 5, 3] {
        let vals = values(revolute_n);
        let count = vals.iter().try_fold(1usize, |acc, v| acc.checked_mul(v.len()).filter(|&c| c <= MAX_SWEEP_STATES));
        if count.is_some() {
            let mut states = vec![Vec::with_capacity(vals.len())];
            for v in &vals {
                states =
                    states.into_iter().flat_map(|s| v.iter().map(move |&x| [s.as_slice(), &[x]].concat())).collect();
            }
            return states;
        }
    }
    // Too many joints: the mid state, all-lower, all-upper, and each joint alone at its values.
    let vals = values(9);
    let mid: Vec<f32> = tree.joints.iter().map(|j| 0.5 * (j.limits[0] + j.limits[1])).collect();
    let mut states = vec![mid.clone()];
    states.push(tree.joints.iter().map(|j| j.limits[0]).collect());
    states.push(tree.joints.iter().map(|j| j.limits[1]).collect());
    for (i, v) in vals.iter().enumerate() {
        for &x in v {
            let mut s = mid.clone();
            s[i] = x;
            states.push(s);
        }
    }
    states
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::object::ObjectState;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::sync::OnceLock;

    /// `shared/testdata` beside the repository (as in CI), or `$KINEDIFF_TESTDATA`.
    fn testdata() -> PathBuf {
        match std::env::var_os("KINEDIFF_TESTDATA") {
            Some(p) => PathBuf::from(p),
            None => Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/testdata"),
        }
    }

    /// The PartNet-Mobility object, or `None` (with a note on stderr) when the test data is not
    /// beside this checkout: it is not ours to commit, so a bare clone skips these tests; under
    /// `CI=true` (CI has the data) a missing file fails the test instead.
    fn urdf_45940() -> Option<PathBuf> {
        let ci = std::env::var("CI").is_ok_and(|v| v == "true" || v == "1");
        present_or_skip(testdata().join("partnet-mobility/45940/mobility.urdf"), ci)
    }

    fn present_or_skip(p: PathBuf, ci: bool) -> Option<PathBuf> {
        if p.is_file() {
            return Some(p);
        }
        let note = format!("test object missing: {} (set KINEDIFF_TESTDATA to the testdata folder)", p.display());
        assert!(!ci, "{note}; CI=true, so the PartNet-Mobility tests fail instead of skipping");
        eprintln!("skipped: {note}");
        None
    }

    /// Found by the fuzzer (issue 25): 200 000 nested tags kept urdf-rs parsing for minutes.
    #[test]
    fn deeply_nested_xml_is_refused_at_once() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("deep.urdf");
        let text = format!("<robot name=\"r\"><link name=\"l\">{}</link></robot>", "<a>".repeat(200_000));
        std::fs::write(&p, text).unwrap();
        let t = std::time::Instant::now();
        let e = load_urdf(&p, None).unwrap_err().to_string();
        assert!(e.contains("deep.urdf") && e.contains("nested more than 64"), "{e}");
        assert!(t.elapsed().as_secs_f64() < 1.0, "took {:?}", t.elapsed());
        // Comments, declarations, self-closing tags and quoted '>' do not count.
        let ok = "<?xml version=\"1.0\"?><!-- <a><a> --><robot name=\"a>b\"><link name=\"x\"/><link name='y'/></robot>";
        assert_eq!(check_xml_depth(ok), Ok(()));
        assert!(check_xml_depth(&"<a>".repeat(65)).is_err());
        assert!(check_xml_depth(&"<a/>".repeat(10_000)).is_ok());
    }

    /// Finding 7 of issue 25: the PartNet-Mobility tests passed silently in CI without the data.
    #[test]
    fn missing_test_data_fails_under_ci_and_skips_elsewhere() {
        let missing = PathBuf::from("/nonexistent/partnet-mobility/45940/mobility.urdf");
        assert_eq!(present_or_skip(missing.clone(), false), None);
        let ci = std::panic::catch_unwind(|| present_or_skip(missing, true)).unwrap_err();
        let msg = ci.downcast_ref::<String>().cloned().unwrap_or_default();
        assert!(msg.contains("CI=true") && msg.contains("mobility.urdf"), "{msg}");
    }

    fn object() -> Option<&'static ArticulatedObject> {
        static OBJ: OnceLock<ArticulatedObject> = OnceLock::new();
        let path = urdf_45940()?;
        Some(OBJ.get_or_init(|| load_urdf(&path, None).expect("45940 loads")))
    }

    /// Area-weighted surface samples: (point, unit face normal).
    fn sample(mesh: &TriMesh, n: usize, rng: &mut ChaCha8Rng) -> Vec<(Vec3, Vec3)> {
        let mut cdf = Vec::with_capacity(mesh.faces.len());
        let mut acc = 0.0f64;
        for i in 0..mesh.faces.len() {
            acc += mesh.face_area(i) as f64;
            cdf.push(acc);
        }
        (0..n)
            .map(|_| {
                let r = rng.random::<f64>() * acc;
                let i = cdf.partition_point(|&c| c < r).min(cdf.len() - 1);
                let [a, b, c] = mesh.triangle(i);
                let (mut u, mut v) = (rng.random::<f32>(), rng.random::<f32>());
                if u + v > 1.0 {
                    (u, v) = (1.0 - u, 1.0 - v);
                }
                (a + (b - a) * u + (c - a) * v, mesh.face_normal(i))
            })
            .collect()
    }

    fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    /// An axis-aligned box OBJ from `lo` to `hi` (outward faces).
    fn box_obj(lo: Vec3, hi: Vec3) -> String {
        let mut s = String::new();
        for i in 0..8 {
            let v = Vec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            );
            s += &format!("v {} {} {}\n", v.x, v.y, v.z);
        }
        for f in [
            [1, 3, 2],
            [2, 3, 4],
            [5, 6, 8],
            [5, 8, 7],
            [1, 2, 6],
            [1, 6, 5],
            [3, 7, 8],
            [3, 8, 4],
            [1, 5, 7],
            [1, 7, 3],
            [2, 4, 8],
            [2, 8, 6],
        ] {
            s += &format!("f {} {} {}\n", f[0], f[1], f[2]);
        }
        s
    }

    #[test]
    fn rpy_follows_urdf_convention() {
        use std::f64::consts::FRAC_PI_2;
        let close = |a: DVec3, b: DVec3| (a - b).length() < 1e-12;
        assert!(close(urdf_rpy_rotation([0.0, 0.0, FRAC_PI_2]) * DVec3::X, DVec3::Y));
        assert!(close(urdf_rpy_rotation([FRAC_PI_2, 0.0, 0.0]) * DVec3::Y, DVec3::Z));
        assert!(close(urdf_rpy_rotation([0.0, FRAC_PI_2, 0.0]) * DVec3::Z, DVec3::X));
        // Roll first, yaw last (fixed axes): x -> x (roll) -> y (yaw).
        assert!(close(urdf_rpy_rotation([FRAC_PI_2, 0.0, FRAC_PI_2]) * DVec3::X, DVec3::Y));
    }

    #[test]
    fn limit_velocity_is_added_only_where_missing() {
        let s = add_missing_limit_velocity(r#"<limit lower="0" upper="1"/><limit velocity="2"/><limits/>"#);
        assert_eq!(s, r#"<limit velocity="0" lower="0" upper="1"/><limit velocity="2"/><limits/>"#);
        let base = Path::new("/a/b");
        assert_eq!(resolve_mesh_path(base, "m/x.obj"), PathBuf::from("/a/b/m/x.obj"));
        assert_eq!(resolve_mesh_path(base, "package://pkg/m/x.obj"), PathBuf::from("/a/b/m/x.obj"));
        assert_eq!(resolve_mesh_path(base, "file:///c/x.obj"), PathBuf::from("/c/x.obj"));
    }

    #[test]
    fn partnet_45940_loads_with_its_joints() {
        let Some(obj) = object() else { return };
        assert_eq!(obj.n_parts(), 4);
        assert_eq!(obj.info.part_names, ["link_3", "link_0", "link_1", "link_2"]);
        assert_eq!(obj.info.category, "urdf:partnet_3b98711b877ae402824662341ce2b233");
        let p = &obj.info.params;
        assert_eq!(p["robot"], "partnet_3b98711b877ae402824662341ce2b233");
        assert_eq!(p["canonical_link"], "link_3");
        assert_eq!(p["meshes"], 66);
        assert_eq!(p["parts"][0]["links"], json!(["base", "link_3"]));
        assert_eq!(p["parts"][3]["links"], json!(["link_2"]));
        assert!(p["source"].as_str().unwrap().ends_with("mobility.urdf"));

        let j = &obj.tree().joints;
        assert_eq!(j.len(), 3);
        let kinds: Vec<_> = j.iter().map(|j| j.kind).collect();
        assert_eq!(kinds, [JointKind::Revolute, JointKind::Revolute, JointKind::Prismatic]);
        let names: Vec<_> = j.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, ["joint_0", "joint_1", "joint_2"]);
        assert_eq!((j[0].parent, j[0].child, j[1].child, j[2].child), (0, 1, 2, 3));
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-6;
        assert!(close(j[0].origin, Vec3::new(0.680_223, 0.619_277, 0.316_699_54)), "{}", j[0].origin);
        assert!(close(j[0].axis, Vec3::Y) && close(j[1].axis, -Vec3::Y) && close(j[2].axis, Vec3::Z));
        assert!(close(j[1].origin, Vec3::new(-0.706_434, 0.619_277, 0.321_674_24)), "{}", j[1].origin);
        assert_eq!(j[0].limits, [0.0, 2.967_059_7]);
        assert_eq!(j[1].limits, [0.0, 2.967_059_7]);
        assert_eq!(j[2].limits, [0.0, 0.48]);

        // The scale bounds every vertex at the extreme states, with little slack.
        let mut far = 0.0f32;
        for q in [[0.0, 0.0, 0.0], [2.967, 2.967, 0.48], [1.5, 1.5, 0.24]] {
            let st = obj.at_state(&q).unwrap();
            for m in st.part_meshes() {
                far = m.vertices.iter().fold(far, |f, v| f.max(v.length()));
            }
        }
        assert!(far <= obj.info.scale && far > obj.info.scale / 1.1, "far {far} scale {}", obj.info.scale);
    }

    #[test]
    fn partnet_45940_articulates_through_its_limits() {
        let Some(obj) = object() else { return };
        let rest = obj.at_state(&[0.0, 0.0, 0.0]).unwrap();
        let rest_meshes = rest.part_meshes();
        for (ji, part) in [(0usize, 1usize), (1, 2)] {
            let joint = &obj.tree().joints[ji];
            for theta in [0.5f32, joint.limits[1]] {
                let mut q = [0.0; 3];
                q[ji] = theta;
                let st = obj.at_state(&q).unwrap();
                // The hinge line stays put.
                for t in [-0.5f32, 0.0, 0.7] {
                    let a = joint.origin + joint.axis * t;
                    assert!((st.motions[part].apply(a) - a).length() < 1e-5);
                }
                // The vertex farthest from the hinge swings by the chord of theta, and opens
                // towards the front (+z).
                let m = &rest_meshes[part];
                let dist = |v: Vec3| (v - joint.origin).reject_from(joint.axis).length();
                let far = m.vertices.iter().copied().max_by(|a, b| dist(*a).total_cmp(&dist(*b))).unwrap();
                let moved = st.motions[part].apply(far);
                let chord = 2.0 * dist(far) * (theta / 2.0).sin();
                assert!(dist(far) > 0.3, "door {part} is {} wide", dist(far));
                assert!(((moved - far).length() - chord).abs() < 1e-4);
                if theta == 0.5 {
                    assert!(moved.z > far.z + 0.1, "door {part} opens towards -z: {far} -> {moved}");
                }
                // Other parts do not move.
                for k in (0..4).filter(|&k| k != part) {
                    assert!((st.motions[k].apply(far) - far).length() < 1e-6);
                }
            }
        }
        // The drawer translates by exactly theta along +z.
        let st = obj.at_state(&[0.0, 0.0, 0.48]).unwrap();
        let moved = &st.part_meshes()[3];
        for (a, b) in rest_meshes[3].vertices.iter().zip(&moved.vertices) {
            assert!((*b - *a - Vec3::new(0.0, 0.0, 0.48)).length() < 1e-5);
        }
        assert!(obj.at_state(&[0.0, 0.0, 0.5]).is_err());
    }

    /// Fractions over all parts' surface samples: (|sdf| < 1e-4, label right away from contacts,
    /// positive 1 cm outward, negative 2 mm inward).
    fn surface_agreement(st: &ObjectState, per_part: usize, rng: &mut ChaCha8Rng) -> [f64; 4] {
        let mut counts = [0usize; 4];
        let mut totals = [0usize; 4];
        for (k, mesh) in st.part_meshes().iter().enumerate() {
            for (p, n) in sample(mesh, per_part, rng) {
                totals[0] += 1;
                counts[0] += (st.part_sdf(k, p).abs() < 1e-4) as usize;
                let away = (0..st.object.n_parts()).filter(|&j| j != k).all(|j| st.part_sdf(j, p) > 2e-3);
                if away {
                    totals[1] += 1;
                    counts[1] += (st.sdf(p).1 as usize == k) as usize;
                }
                totals[2] += 1;
                counts[2] += (st.part_sdf(k, p + n * 0.01) > 0.0) as usize;
                totals[3] += 1;
                counts[3] += (st.part_sdf(k, p - n * 0.002) < 0.0) as usize;
            }
        }
        std::array::from_fn(|i| counts[i] as f64 / totals[i].max(1) as f64)
    }

    #[test]
    fn urdf_object_matches_its_own_meshes_at_several_joint_states() {
        let Some(obj) = object() else { return };
        let mut rng = ChaCha8Rng::seed_from_u64(45940);
        for q in [[0.0, 0.0, 0.0], [0.4, 1.2, 0.1], [2.967, 2.0, 0.48]] {
            let st = obj.at_state(&q).unwrap();
            let [on, label, outward, inward] = surface_agreement(&st, 60, &mut rng);
            eprintln!("q {q:?}: on-surface {on:.3} label {label:.3} outward+ {outward:.3} inward- {inward:.3}");
            assert!(on > 0.999, "q {q:?}: only {on} of the surface samples have |sdf| < 1e-4");
            assert!(label > 0.95, "q {q:?}: labels right for {label}");
            assert!(outward > 0.9, "q {q:?}: 1 cm outward positive for {outward}");
            // The double-sided soup, left as loaded, has no inside at all (its winding numbers
            // cancel); after the clean-up the thin boards are solid.
            assert!(inward > 0.9, "q {q:?}: 2 mm inward negative for {inward}");
        }
    }

    fn toy_dir(extra_joint: &str) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        write(dir.path(), "block.obj", &box_obj(Vec3::ZERO, Vec3::new(0.1, 0.2, 0.3)));
        let urdf = format!(
            r#"<?xml version="1.0"?>
<robot name="toy">
  <link name="world"/>
  <link name="body">
    <visual><origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/><geometry><mesh filename="block.obj"/></geometry></visual>
  </link>
  <link name="plate">
    <visual><origin xyz="0 0 0.5" rpy="0.3 0.2 0.1"/><geometry><mesh filename="block.obj"/></geometry></visual>
  </link>
  <link name="lid">
    <visual><origin xyz="0 0 0.05"/><geometry><box size="0.2 0.1 0.02"/></geometry></visual>
  </link>
  <link name="slide">
    <visual><geometry><mesh filename="block.obj" scale="2 1 1"/></geometry></visual>
  </link>
  <joint name="mount" type="fixed">
    <origin xyz="1 2 3" rpy="0.3 -0.2 0.9"/><parent link="world"/><child link="body"/>
  </joint>
  <joint name="weld" type="fixed">
    <origin xyz="0 0 1" rpy="1.5707963267948966 0 0"/><parent link="body"/><child link="plate"/>
  </joint>
  <joint name="hinge" type="continuous">
    <origin xyz="0 0.1 0.2" rpy="0 0 1.5707963267948966"/><axis xyz="2 0 0"/><parent link="plate"/><child link="lid"/>
  </joint>
  <joint name="rail" type="prismatic">
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><parent link="lid"/><child link="slide"/><limit lower="-0.1" upper="0.2"/>
  </joint>
  {extra_joint}
</robot>"#
        );
        write(dir.path(), "toy.urdf", &urdf);
        dir
    }

    #[test]
    fn fixed_links_merge_and_frames_chain_through_origins() {
        let dir = toy_dir("");
        let obj = load_urdf(&dir.path().join("toy.urdf"), Some("toy")).unwrap();
        assert_eq!(obj.info.category, "toy");
        assert_eq!(obj.info.part_names, ["body", "lid", "slide"]);
        assert_eq!(obj.info.params["parts"][0]["links"], json!(["world", "body", "plate"]));
        let close = |a: Vec3, b: Vec3| (a - b).length() < 1e-5;
        let rz = DMat3::from_rotation_z(std::f64::consts::FRAC_PI_2);
        let rx = DMat3::from_rotation_x(std::f64::consts::FRAC_PI_2);
        // Canonical = body's frame: body's block is rotated by its visual origin only.
        let (lo, hi) = obj.parts[0].rest_mesh().bounds().unwrap();
        let body = DPose { rot: rz, trans: DVec3::new(0.1, 0.0, 0.0) };
        let plate = DPose { rot: rx, trans: DVec3::new(0.0, 0.0, 1.0) }
            .mul(&DPose { rot: urdf_rpy_rotation([0.3, 0.2, 0.1]), trans: DVec3::new(0.0, 0.0, 0.5) });
        let corners: Vec<DVec3> = (0..8)
            .map(|i| DVec3::new((i & 1) as f64 * 0.1, ((i >> 1) & 1) as f64 * 0.2, ((i >> 2) & 1) as f64 * 0.3))
            .collect();
        let expect = corners
            .iter()
            .map(|c| body.rot * *c + body.trans)
            .chain(corners.iter().map(|c| plate.rot * *c + plate.trans));
        let (elo, ehi) = expect.fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
        assert!(close(lo, elo.as_vec3()) && close(hi, ehi.as_vec3()), "{lo} {hi} vs {elo} {ehi}");
        // Hinge: child frame = plate * Tr(0, .1, .2) Rz(90); its x axis in the canonical frame.
        let hinge_frame = DPose { rot: rx, trans: DVec3::new(0.0, 0.0, 1.0) }
            .mul(&DPose { rot: rz, trans: DVec3::new(0.0, 0.1, 0.2) });
        let j = &obj.tree().joints;
        assert_eq!(j[0].kind, JointKind::Revolute);
        assert_eq!(j[0].limits, [-std::f32::consts::PI, std::f32::consts::PI]);
        assert!(close(j[0].origin, hinge_frame.trans.as_vec3()), "{}", j[0].origin);
        assert!(close(j[0].axis, (hinge_frame.rot * DVec3::X).as_vec3()), "{}", j[0].axis);
        assert!(close(j[0].axis, Vec3::Z), "{}", j[0].axis);
        // The lid box (0.2 x 0.1 x 0.02, 5 cm above the hinge frame) rotated by Rx(90) Rz(90).
        let (lo, hi) = obj.parts[1].rest_mesh().bounds().unwrap();
        let centre = (hinge_frame.rot * DVec3::new(0.0, 0.0, 0.05) + hinge_frame.trans).as_vec3();
        let half = (hinge_frame.rot * DVec3::new(0.1, 0.05, 0.01)).abs().as_vec3();
        assert!(close(lo, centre - half) && close(hi, centre + half), "{lo} {hi}");
        // The rail rides on the lid: its axis turns with the hinge.
        let rail =
            DPose { rot: hinge_frame.rot, trans: hinge_frame.rot * DVec3::new(0.5, 0.0, 0.0) + hinge_frame.trans };
        assert_eq!((j[1].parent, j[1].child, j[1].kind), (1, 2, JointKind::Prismatic));
        assert_eq!(j[1].limits, [-0.1, 0.2]);
        assert!(close(j[1].axis, (rail.rot * DVec3::Z).as_vec3()));
        let (lo, _) = obj.parts[2].rest_mesh().bounds().unwrap();
        assert!(close(lo, (rail.trans + (rail.rot * DVec3::new(0.2, 0.2, 0.3)).min(DVec3::ZERO)).as_vec3()), "{lo}");
        let st = obj.at_state(&[std::f32::consts::FRAC_PI_2, 0.2]).unwrap();
        let m = st.motions[2];
        let expect = Pose::rotation_about_line(j[0].origin, j[0].axis, std::f32::consts::FRAC_PI_2)
            * Pose::from_translation(j[1].axis * 0.2);
        assert!(close(m.apply(Vec3::ONE), expect.apply(Vec3::ONE)));
        // Closed blocks come out watertight and outward: the block's centre is inside.
        let c = (body.rot * DVec3::new(0.05, 0.1, 0.15) + body.trans).as_vec3();
        assert!(obj.parts[0].sdf_rest(c) < -0.04);
        assert!(obj.parts[0].sdf_rest(c + Vec3::new(0.0, 0.0, 0.2)) > 0.0);
    }

    #[test]
    fn broken_urdfs_are_refused_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let bad = write(dir.path(), "broken.urdf", "<robot name='x'><link name='a'></robot>");
        let err = load_urdf(&bad, None).unwrap_err().to_string();
        assert!(err.contains("broken.urdf"), "{err}");
        let err = load_urdf(&dir.path().join("absent.urdf"), None).unwrap_err().to_string();
        assert!(err.contains("absent.urdf"), "{err}");
        let missing = write(
            dir.path(),
            "missing.urdf",
            r#"<robot name="m"><link name="shell"><visual><geometry><mesh filename="meshes/nowhere.obj"/></geometry></visual></link></robot>"#,
        );
        let err = load_urdf(&missing, None).unwrap_err().to_string();
        assert!(err.contains("nowhere.obj") && err.contains("shell"), "{err}");
    }

    #[test]
    fn unsupported_joints_and_axes_are_refused() {
        let dir = toy_dir(
            r#"<link name="free"/><joint name="drift" type="floating"><parent link="lid"/><child link="free"/></joint>"#,
        );
        let err = load_urdf(&dir.path().join("toy.urdf"), None).unwrap_err().to_string();
        assert!(err.contains("floating") && err.contains("drift") && err.contains("toy.urdf"), "{err}");
        let dir = toy_dir(
            r#"<link name="tip"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
               <joint name="bad_axis" type="revolute"><axis xyz="0 0 0"/><parent link="lid"/><child link="tip"/><limit lower="0" upper="1"/></joint>"#,
        );
        let err = load_urdf(&dir.path().join("toy.urdf"), None).unwrap_err().to_string();
        assert!(err.contains("bad_axis") && err.contains("zero length"), "{err}");
        let dir = toy_dir(
            r#"<link name="tip"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
               <joint name="tip_joint" type="revolute"><axis xyz="0 0 1"/><parent link="lid"/><child link="tip"/><limit lower="0" upper="1"/></joint>
               <joint name="again" type="fixed"><parent link="body"/><child link="tip"/></joint>"#,
        );
        let err = load_urdf(&dir.path().join("toy.urdf"), None).unwrap_err().to_string();
        assert!(err.contains("two joints"), "{err}");
        // A sphere tessellates into a closed part.
        let dir = toy_dir(
            r#"<link name="tip"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
               <joint name="tip_joint" type="revolute"><axis xyz="0 0 1"/><parent link="lid"/><child link="tip"/><limit lower="0" upper="1"/></joint>"#,
        );
        let obj = load_urdf(&dir.path().join("toy.urdf"), None).unwrap();
        assert_eq!(obj.n_parts(), 4);
        let stats = &obj.info.params["parts"][3]["cleanup"];
        assert_eq!((stats["pieces"].as_u64(), stats["closed_pieces"].as_u64()), (Some(1), Some(1)), "{stats}");
    }

    /// Timings and sign statistics for the report: `cargo test -p kinediff-data urdf_report --
    /// --ignored --nocapture` (best in release).
    #[test]
    #[ignore]
    fn urdf_report() {
        let t = std::time::Instant::now();
        let Some(path) = urdf_45940() else { return };
        let obj = load_urdf(&path, None).unwrap();
        eprintln!("load: {:.3} s", t.elapsed().as_secs_f64());
        eprintln!("{}", serde_json::to_string_pretty(&obj.info.params["parts"]).unwrap());
        let st = obj.at_state(&[1.0, 0.5, 0.2]).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let s = obj.info.scale;
        let pts: Vec<Vec3> = (0..10_000)
            .map(|_| Vec3::new(rng.random_range(-s..s), rng.random_range(-s..s), rng.random_range(-s..s)))
            .collect();
        let t = std::time::Instant::now();
        let inside = pts.iter().filter(|p| st.sdf(**p).0 < 0.0).count();
        eprintln!("10k uniform object SDF queries: {:.3} s ({inside} inside)", t.elapsed().as_secs_f64());
        let surface: Vec<(Vec3, Vec3)> = st.part_meshes().iter().flat_map(|m| sample(m, 2500, &mut rng)).collect();
        let near: Vec<Vec3> = surface.iter().map(|(p, n)| *p + *n * (rng.random::<f32>() * 0.04 - 0.02)).collect();
        let t = std::time::Instant::now();
        let inside = near.iter().filter(|p| st.sdf(**p).0 < 0.0).count();
        eprintln!("10k near-surface object SDF queries: {:.3} s ({inside} inside)", t.elapsed().as_secs_f64());
        for q in [[0.0, 0.0, 0.0], [1.0, 0.5, 0.2]] {
            let st = obj.at_state(&q).unwrap();
            let [on, label, outward, inward] = surface_agreement(&st, 2000, &mut rng);
            eprintln!("q {q:?}: on-surface {on:.4} label {label:.4} outward+ {outward:.4} inward- {inward:.4}");
        }
    }
}
