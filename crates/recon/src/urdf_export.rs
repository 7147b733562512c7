//! URDF export of a reconstruction: a digital twin that loads in a simulator.
//!
//! Layout (PartNet-Mobility's, so our importer reads it back into the same canonical frame):
//! an empty root link `root`, a fixed joint rotating the canonical frame (+y up, +z front) into
//! URDF's +z up, then one link per part with its mesh (OBJ, metres). Every part's link frame
//! sits on its joint's axis point `l` with the canonical axes, so a revolute joint turns about
//! its link origin as URDF wants; the meshes are written in their link frames at state 0.

use crate::error::{ReconError, Result};
use kinediff_geom::{JointKind, KinematicTree, TriMesh};
use std::fmt::Write as _;
use std::path::Path;

/// Effort and velocity written into every `<limit>` (URDF requires them; unknown here).
const LIMIT_EFFORT: f32 = 10.0;
const LIMIT_VELOCITY: f32 = 1.0;
/// The empty root link (PartNet-Mobility's `base`; renamed so that a part may be called base).
const ROOT_LINK: &str = "root";

/// Writes `dir/<name>.urdf` and `dir/meshes/<part>.obj` for parts `rest` (canonical metres,
/// each at its joint's state 0), named `part_names`, jointed by `tree` (canonical frame).
/// Returns the URDF's path.
pub fn write_urdf(dir: &Path, name: &str, part_names: &[String], rest: &[TriMesh], tree: &KinematicTree) -> Result<std::path::PathBuf> {
    if rest.len() != tree.n_parts || part_names.len() != tree.n_parts {
        return Err(ReconError::Invalid(format!(
            "URDF export: {} meshes and {} names for {} parts",
            rest.len(),
            part_names.len(),
            tree.n_parts
        )));
    }
    let meshes = dir.join("meshes");
    std::fs::create_dir_all(&meshes).map_err(|e| ReconError::io(&meshes, e))?;
    // Link frame origin of every part, in the canonical frame.
    let mut origin = vec![glam::Vec3::ZERO; tree.n_parts];
    let mut parent_joint = vec![None; tree.n_parts];
    for (ji, j) in tree.joints.iter().enumerate() {
        origin[j.child] = match j.kind {
            JointKind::Revolute => j.origin,
            JointKind::Prismatic => origin[j.parent],
        };
        parent_joint[j.child] = Some(ji);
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
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0"?>"#);
    let _ = writeln!(x, r#"<!-- Written by kinediff {}: a reconstructed articulated object. -->"#, env!("CARGO_PKG_VERSION"));
    let _ = writeln!(x, r#"<robot name="{}">"#, xml_escape(name));
    let _ = writeln!(x, r#"  <link name="{ROOT_LINK}"/>"#);
    for k in 0..tree.n_parts {
        let file = format!("{}.obj", links[k]);
        let local = rest[k].transformed(&kinediff_geom::Pose::from_translation(-origin[k]));
        kinediff_geom::mesh_io::write_obj(meshes.join(&file), &local)?;
        let _ = writeln!(x, r#"  <link name="{}">"#, links[k]);
        for tag in ["visual", "collision"] {
            let _ = writeln!(x, r#"    <{tag}><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/{file}"/></geometry></{tag}>"#);
        }
        let _ = writeln!(x, r#"  </link>"#);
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
        let _ = writeln!(x, r#"  </joint>"#);
    }
    let _ = writeln!(x, "</robot>");
    let path = urdf_path(dir, name);
    std::fs::write(&path, x).map_err(|e| ReconError::io(&path, e))?;
    Ok(path)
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
        let path = write_urdf(dir.path(), "box & co", &names, &[base, lid, drawer], &tree).unwrap();

        let robot = urdf_rs::read_file(&path).unwrap();
        assert_eq!(robot.links.len(), 4);
        assert_eq!(robot.joints.len(), 3);
        let hinge = robot.joints.iter().find(|j| j.name == "hinge").unwrap();
        assert_eq!(hinge.limit.upper, 2.0);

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
