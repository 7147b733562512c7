//! The URDF of a simulator twin: a reconstruction that loads in PyBullet, MuJoCo and ROS tools.
//!
//! Layout (PartNet-Mobility's, so our importer reads it back into the same canonical frame):
//! an empty root link `root`, a fixed joint rotating the canonical frame (+y up, +z front) into
//! URDF's +z up, then one link per part. Every part's link frame sits on its joint's axis point
//! `l` with the canonical axes, so a revolute joint turns about its link origin as URDF wants;
//! the meshes are written in their link frames at state 0: `meshes/<link>.obj` (visual) and
//! `meshes/<link>_collision_<i>.obj` (convex pieces), with an `<inertial>` from the twin part.

use super::{MassSource, TwinConfig, TwinPart, build_parts};
use crate::error::{ReconError, Result};
use kinediff_geom::{JointKind, KinematicTree, TriMesh};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Effort and velocity written into every `<limit>` (URDF requires them; unknown here).
const LIMIT_EFFORT: f32 = 10.0;
const LIMIT_VELOCITY: f32 = 1.0;
/// Viscous damping of every joint (N m s/rad, N s/m): enough that a released lid does not
/// bounce off its limit forever, little enough that it still falls shut (docs/twin.md).
const JOINT_DAMPING: f32 = 0.05;
/// The empty root link (PartNet-Mobility's `base`; renamed so that a part may be called base).
const ROOT_LINK: &str = "root";
/// The root link's mass: a simulator reads a link without one as 1 kg (PyBullet) or refuses it
/// (MuJoCo's compiler, for a moving body); kept negligible against any part.
const ROOT_MASS_KG: f32 = 1e-3;

/// What [`write_urdf`] wrote.
#[derive(Debug, Clone, Serialize)]
pub struct UrdfTwin {
    /// The URDF file.
    pub path: PathBuf,
    /// Density used, kg/m³.
    pub density_kg_m3: f32,
    /// One entry per part, in part order.
    pub links: Vec<LinkSummary>,
}

/// One link of the written URDF, as result.json reports it.
#[derive(Debug, Clone, Serialize)]
pub struct LinkSummary {
    /// The part's name.
    pub part: String,
    /// Its link's name in the URDF.
    pub link: String,
    /// Kilograms.
    pub mass_kg: f32,
    /// Enclosed volume, cubic metres.
    pub volume_m3: f32,
    /// Centre of mass in the link frame, metres.
    pub center_of_mass_link: [f32; 3],
    /// What the mass was computed on.
    pub mass_from: MassSource,
    /// Convex collision pieces.
    pub collision_pieces: usize,
    /// Triangles of all collision pieces together.
    pub collision_faces: usize,
    /// Triangles of the visual mesh.
    pub visual_faces: usize,
}

/// Writes `dir/<name>.urdf` and its meshes for parts `rest` (canonical metres, each at its
/// joint's state 0), named `part_names`, coloured `colors` (linear RGBA), jointed by `tree`
/// (canonical frame), with the twin `cfg` (density: `cfg`'s, else the category `name`'s).
pub fn write_urdf(
    dir: &Path,
    name: &str,
    part_names: &[String],
    rest: &[TriMesh],
    colors: &[[f32; 4]],
    tree: &KinematicTree,
    cfg: &TwinConfig,
) -> Result<UrdfTwin> {
    if rest.len() != tree.n_parts || part_names.len() != tree.n_parts || colors.len() != tree.n_parts {
        return Err(ReconError::Invalid(format!(
            "URDF export: {} meshes, {} names and {} colours for {} parts",
            rest.len(),
            part_names.len(),
            colors.len(),
            tree.n_parts
        )));
    }
    let meshes = dir.join("meshes");
    std::fs::create_dir_all(&meshes).map_err(|e| ReconError::io(&meshes, e))?;
    // Link frame origin of every part, in the canonical frame.
    let mut origin = vec![glam::Vec3::ZERO; tree.n_parts];
    for j in &tree.joints {
        origin[j.child] = match j.kind {
            JointKind::Revolute => j.origin,
            JointKind::Prismatic => origin[j.parent],
        };
    }
    // Unique link names; the empty root keeps a name no part gets.
    let mut links: Vec<String> = Vec::with_capacity(part_names.len());
    for n in part_names {
        let mut l = link_name(n);
        while l == ROOT_LINK || links.contains(&l) {
            l.push('_');
        }
        links.push(l);
    }
    let local: Vec<TriMesh> = (0..tree.n_parts).map(|k| rest[k].transformed(&kinediff_geom::Pose::from_translation(-origin[k]))).collect();
    let density = cfg.density_for(name);
    let twin = build_parts(&local, density, cfg)?;

    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(x, r#"<!-- Written by kinediff {}: a reconstructed articulated object (docs/twin.md). -->"#, env!("CARGO_PKG_VERSION"));
    let _ = writeln!(x, r#"<robot name="{}">"#, xml_escape(name));
    // MuJoCo reads URDF too: keep the mesh paths as written, and every link a body of its own
    // (it would weld the root and base into the world body, dropping their masses).
    let _ = writeln!(x, r#"  <mujoco><compiler strippath="false" fusestatic="false" balanceinertia="true" discardvisual="true"/></mujoco>"#);
    let _ = writeln!(x, r#"  <link name="{ROOT_LINK}">"#);
    let i = ROOT_MASS_KG * 1e-4;
    let _ = writeln!(x, r#"    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="{ROOT_MASS_KG}"/><inertia ixx="{i}" ixy="0" ixz="0" iyy="{i}" iyz="0" izz="{i}"/></inertial>"#);
    let _ = writeln!(x, r#"  </link>"#);
    let mut summary = Vec::with_capacity(tree.n_parts);
    for (k, part) in twin.iter().enumerate() {
        write_link(&mut x, &meshes, &links[k], part, colors[k])?;
        summary.push(LinkSummary {
            part: part_names[k].clone(),
            link: links[k].clone(),
            mass_kg: part.mass.mass_kg,
            volume_m3: part.mass.volume_m3,
            center_of_mass_link: part.mass.center_of_mass.to_array(),
            mass_from: part.mass_source,
            collision_pieces: part.collision.len(),
            collision_faces: part.collision.iter().map(|c| c.faces.len()).sum(),
            visual_faces: part.visual.faces.len(),
        });
    }
    // Canonical +y up, +z front -> URDF +z up: a quarter turn about x.
    let _ = writeln!(x, r#"  <joint name="{ROOT_LINK}_to_{}" type="fixed">"#, links[0]);
    let _ = writeln!(x, r#"    <parent link="{ROOT_LINK}"/><child link="{}"/>"#, links[0]);
    let _ = writeln!(x, r#"    <origin xyz="0 0 0" rpy="{} 0 0"/>"#, std::f32::consts::FRAC_PI_2);
    let _ = writeln!(x, r#"  </joint>"#);
    for j in &tree.joints {
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
        };
        let rel = origin[j.child] - origin[j.parent];
        let _ = writeln!(x, r#"  <joint name="{}" type="{kind}">"#, xml_escape(&j.name));
        let _ = writeln!(x, r#"    <parent link="{}"/><child link="{}"/>"#, links[j.parent], links[j.child]);
        let _ = writeln!(x, r#"    <origin xyz="{} {} {}" rpy="0 0 0"/>"#, rel.x, rel.y, rel.z);
        let a = j.axis.normalize();
        let _ = writeln!(x, r#"    <axis xyz="{} {} {}"/>"#, a.x, a.y, a.z);
        let _ = writeln!(
            x,
            r#"    <limit lower="{}" upper="{}" effort="{LIMIT_EFFORT}" velocity="{LIMIT_VELOCITY}"/>"#,
            j.limits[0], j.limits[1]
        );
        let _ = writeln!(x, r#"    <dynamics damping="{JOINT_DAMPING}" friction="0"/>"#);
        let _ = writeln!(x, r#"  </joint>"#);
    }
    let _ = writeln!(x, "</robot>");
    let path = urdf_path(dir, name);
    std::fs::write(&path, x).map_err(|e| ReconError::io(&path, e))?;
    Ok(UrdfTwin { path, density_kg_m3: density, links: summary })
}

/// Writes one `<link>` with its inertial, visual and collision meshes.
fn write_link(x: &mut String, meshes: &Path, link: &str, part: &TwinPart, color: [f32; 4]) -> Result<()> {
    let file = format!("{link}.obj");
    kinediff_geom::mesh_io::write_obj(meshes.join(&file), &part.visual)?;
    let m = &part.mass;
    let (c, t) = (m.center_of_mass, m.inertia);
    let _ = writeln!(x, r#"  <link name="{link}">"#);
    let _ = writeln!(x, r#"    <inertial>"#);
    let _ = writeln!(x, r#"      <origin xyz="{} {} {}" rpy="0 0 0"/>"#, c.x, c.y, c.z);
    let _ = writeln!(x, r#"      <mass value="{}"/>"#, m.mass_kg);
    let _ = writeln!(
        x,
        r#"      <inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/>"#,
        t.x_axis.x, t.y_axis.x, t.z_axis.x, t.y_axis.y, t.z_axis.y, t.z_axis.z
    );
    let _ = writeln!(x, r#"    </inertial>"#);
    let [r, g, b, a] = color;
    let _ = writeln!(
        x,
        r#"    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/{file}"/></geometry><material name="{link}_colour"><color rgba="{r} {g} {b} {a}"/></material></visual>"#
    );
    for (i, piece) in part.collision.iter().enumerate() {
        let piece_file = format!("{link}_collision_{i:02}.obj");
        kinediff_geom::mesh_io::write_obj(meshes.join(&piece_file), piece)?;
        let _ = writeln!(
            x,
            r#"    <collision name="{link}_collision_{i:02}"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/{piece_file}"/></geometry></collision>"#
        );
    }
    let _ = writeln!(x, r#"  </link>"#);
    Ok(())
}

/// A name usable as a URDF link name and a file stem.
/// Where [`write_urdf`] puts the URDF of the object `name` in `dir`.
pub fn urdf_path(dir: &Path, name: &str) -> std::path::PathBuf {
    dir.join(format!("{}.urdf", link_name(name)))
}

fn link_name(name: &str) -> String {
    let s = kinediff_data::files::file_stem(name);
    if s.is_empty() { "part".into() } else { s }
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;
    use kinediff_geom::{Joint, Primitive};

    /// A box on a base with a hinged lid and a sliding drawer, written and read back with our
    /// importer and urdf-rs: the same parts at the same joint states.
    #[test]
    fn written_urdf_loads_back_with_both_importers_and_matches_at_any_state() {
        let base = Primitive::Cuboid { half: Vec3::new(0.2, 0.05, 0.15), round: 0.0 }.mesh();
        let lid = Primitive::Cuboid { half: Vec3::new(0.19, 0.005, 0.14), round: 0.0 }.mesh().transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.06, 0.0)));
        let drawer = Primitive::Cuboid { half: Vec3::new(0.1, 0.02, 0.1), round: 0.0 }.mesh().transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.0, 0.05)));
        let joints = vec![
            Joint { name: "hinge".into(), kind: JointKind::Revolute, parent: 0, child: 1, axis: Vec3::X, origin: Vec3::new(0.0, 0.06, -0.14), limits: [0.0, 2.0] },
            Joint { name: "slide".into(), kind: JointKind::Prismatic, parent: 0, child: 2, axis: Vec3::Z, origin: Vec3::ZERO, limits: [0.0, 0.2] },
        ];
        let tree = KinematicTree::new(3, joints).unwrap();
        let names: Vec<String> = ["root", "lid", "drawer"].iter().map(|s| s.to_string()).collect();
        let dir = tempfile::tempdir().unwrap();
        let twin = write_urdf(dir.path(), "box & co", &names, &[base, lid, drawer], &[[0.5, 0.5, 0.5, 1.0]; 3], &tree, &TwinConfig::default()).unwrap();
        let path = twin.path.clone();
        // Closed cuboids: each mass exact from its own mesh at the fallback density; one convex
        // piece each.
        let vol = [0.4 * 0.1 * 0.3, 0.38 * 0.01 * 0.28, 0.2 * 0.04 * 0.2];
        for (l, v) in twin.links.iter().zip(vol) {
            assert_eq!(l.mass_from, MassSource::ClosedPartMesh);
            assert!((l.mass_kg - 1000.0 * v).abs() < 1e-3 * 1000.0 * v, "{}: {}", l.part, l.mass_kg);
            assert_eq!(l.collision_pieces, 1);
        }
        // The lid's centre of mass in its link frame: its centre less the hinge point.
        let com = Vec3::from_array(twin.links[1].center_of_mass_link);
        assert!(com.distance(Vec3::new(0.0, 0.0, 0.14)) < 1e-4, "{com}");

        let robot = urdf_rs::read_file(&path).unwrap();
        assert_eq!(robot.links.len(), 4);
        assert_eq!(robot.joints.len(), 3);
        let hinge = robot.joints.iter().find(|j| j.name == "hinge").unwrap();
        assert_eq!(hinge.limit.upper, 2.0);
        let lid = robot.links.iter().find(|l| l.name == "lid").unwrap();
        assert!((lid.inertial.mass.value - 1000.0 * vol[1] as f64).abs() < 1e-2);
        assert_eq!((lid.collision.len(), lid.visual.len()), (1, 1));
        assert!(dir.path().join("meshes/lid_collision_00.obj").is_file());

        let obj = kinediff_data::urdf::load_urdf(&path, Some("box")).unwrap();
        assert_eq!(obj.n_parts(), 3);
        let q = [1.1f32, 0.15];
        let ours = {
            let m = tree.part_motions(&q).unwrap();
            let rest = [
                Primitive::Cuboid { half: Vec3::new(0.2, 0.05, 0.15), round: 0.0 }.mesh(),
                Primitive::Cuboid { half: Vec3::new(0.19, 0.005, 0.14), round: 0.0 }.mesh().transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.06, 0.0))),
                Primitive::Cuboid { half: Vec3::new(0.1, 0.02, 0.1), round: 0.0 }.mesh().transformed(&kinediff_geom::Pose::from_translation(Vec3::new(0.0, 0.0, 0.05))),
            ];
            rest.iter().zip(&m).map(|(r, mo)| r.transformed(mo)).collect::<Vec<_>>()
        };
        let back = obj.at_state(&q).unwrap().part_meshes();
        for (a, b) in ours.iter().zip(&back) {
            let (la, ha) = a.bounds().unwrap();
            let (lb, hb) = b.bounds().unwrap();
            assert!((la - lb).length() < 1e-4 && (ha - hb).length() < 1e-4, "{la} {ha} vs {lb} {hb}");
        }
    }
}
