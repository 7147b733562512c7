//! `kinediff view OUT`: a self-contained page, `OUT/viewer.html`, for a reconstruction folder
//! (`kinediff reconstruct --out OUT`): the parts in their preview colours with the observed
//! points, a slider per joint moving its part within the limits, and the joint axes.
//!
//! The page is one file and needs no server: three.js (bundled from npm by `viewer/`, see
//! viewer/README.md) and the reconstruction (object.glb, a subsample of observed.ply, the
//! joints of result.json) are inlined, so it opens from file://, copies with the folder and
//! keeps nothing running. docs/twin.md "Viewer".

use anyhow::Result;
use clap::Args;
use glam::{Mat3, Quat, Vec3};
use kinediff_data::files::write_atomic;
use kinediff_data::output_folder::record_added_file;
use kinediff_data::preview::part_color;
use kinediff_geom::mesh_io::read_ply_points;
use kinediff_geom::{Joint, JointKind};
use serde::Deserialize;
use serde_json::json;
use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The bundle `cd viewer && npm ci && npm run build` writes (three.js and viewer/src/viewer.js).
const BUNDLE: &str = include_str!("../assets/viewer.bundle.js");
/// The page around it, with `@@GENERATOR@@`, `@@TITLE@@` (twice), `@@DATA@@` and `@@BUNDLE@@`.
const TEMPLATE: &str = include_str!("../assets/viewer.html");
/// At most this many observed points go into the page (evenly strided), so it stays light.
pub const MAX_POINTS: usize = 50_000;
/// The largest object.glb inlined (the reconstructions' are below 2 MB).
const MAX_GLB_BYTES: u64 = 256 << 20;

/// Arguments of `view`.
#[derive(Args)]
pub struct ViewArgs {
    /// A reconstruction folder, as `kinediff reconstruct --out` writes it (result.json,
    /// object.glb, observed.ply).
    #[arg(value_name = "OUT")]
    pub dir: PathBuf,
    /// Where to write the page (default: OUT/viewer.html).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Replace an existing page.
    #[arg(long)]
    pub force: bool,
}

/// Why `kinediff view` refused.
#[derive(Debug)]
pub enum ViewError {
    /// OUT is not a folder.
    NotAFolder(PathBuf),
    /// OUT lacks a file a reconstruction folder has.
    Missing { dir: PathBuf, file: &'static str },
    /// A file of OUT is unreadable or contradicts the others.
    Bad { path: PathBuf, why: String },
    /// The page exists and `--force` was not given.
    Exists(PathBuf),
    /// The page's path is a folder or a link.
    NotAFile(PathBuf),
    /// The folder the page would go into does not exist.
    NoFolderFor(PathBuf),
}

impl fmt::Display for ViewError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotAFolder(p) => write!(
                f,
                "{}: not a folder (kinediff view reads the folder kinediff reconstruct --out wrote)",
                p.display()
            ),
            Self::Missing { dir, file } => write!(
                f,
                "{}: not a reconstruction folder: it has no {file} (kinediff reconstruct --out writes result.json, object.glb and observed.ply)",
                dir.display()
            ),
            Self::Bad { path, why } => write!(f, "{}: {why}", path.display()),
            Self::Exists(p) => write!(f, "{} exists; pass --force to replace it", p.display()),
            Self::NotAFile(p) => {
                write!(f, "{}: is a folder or a symbolic link; name a file for the page (--out FILE)", p.display())
            }
            Self::NoFolderFor(p) => {
                write!(f, "{}: its folder does not exist (kinediff view creates no folder)", p.display())
            }
        }
    }
}

impl std::error::Error for ViewError {}

fn bad(path: &Path, why: impl Into<String>) -> ViewError {
    ViewError::Bad { path: path.to_path_buf(), why: why.into() }
}

/// What the viewer needs of result.json (the rest is ignored).
#[derive(Deserialize)]
struct ResultFile {
    category: String,
    base_pose: PoseJson,
    joints: Vec<JointJson>,
    parts: Vec<PartJson>,
}

#[derive(Deserialize)]
struct PoseJson {
    /// Rows of R (canonical -> camera).
    rotation: [[f32; 3]; 3],
    translation: [f32; 3],
}

#[derive(Deserialize)]
struct JointJson {
    name: String,
    #[serde(rename = "type")]
    kind: JointKind,
    parent: String,
    child: String,
    state: f32,
    limits: [f32; 2],
    axis_canonical: [f32; 3],
    origin_canonical: [f32; 3],
}

#[derive(Deserialize)]
struct PartJson {
    name: String,
}

/// A reconstruction folder read and checked for the page.
pub struct Scene {
    /// The page's title.
    pub title: String,
    /// The JSON the page reads (`<script id="kinediff-data">`).
    pub data: serde_json::Value,
}

/// Runs the command.
pub fn run(a: ViewArgs) -> Result<()> {
    let page_path = a.out.clone().unwrap_or_else(|| a.dir.join("viewer.html"));
    // Refuse before reading: nothing to do when the page may not be written.
    if !a.dir.is_dir() {
        return Err(ViewError::NotAFolder(a.dir).into());
    }
    check_page_path(&page_path, a.force)?;
    let scene = read_scene(&a.dir)?;
    let page = render_page(&scene)?;
    // The page joins the files of the kinediff folder that holds the reconstruction, so that
    // `reconstruct --force` (or `demo`) may still replace that folder.
    record_added_file(&a.dir.join("result.json"), &page_path)?;
    write_atomic(&page_path, |w| w.write_all(page.as_bytes()))?;
    println!("{}", page_path.display());
    Ok(())
}

/// Refuses a page path that is a folder or a link, exists without `force`, or whose folder is
/// missing.
fn check_page_path(path: &Path, force: bool) -> Result<(), ViewError> {
    match std::fs::symlink_metadata(path) {
        Err(_) => {
            let parent = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
            if parent.is_dir() { Ok(()) } else { Err(ViewError::NoFolderFor(path.to_path_buf())) }
        }
        Ok(m) if m.is_file() => {
            if force {
                Ok(())
            } else {
                Err(ViewError::Exists(path.to_path_buf()))
            }
        }
        Ok(_) => Err(ViewError::NotAFile(path.to_path_buf())),
    }
}

/// Reads and cross-checks `dir`'s result.json, object.glb and observed.ply.
pub fn read_scene(dir: &Path) -> Result<Scene, ViewError> {
    if !dir.is_dir() {
        return Err(ViewError::NotAFolder(dir.to_path_buf()));
    }
    let file = |name: &'static str| {
        let p = dir.join(name);
        if p.is_file() { Ok(p) } else { Err(ViewError::Missing { dir: dir.to_path_buf(), file: name }) }
    };
    let (result_path, glb_path, observed_path) = (file("result.json")?, file("object.glb")?, file("observed.ply")?);
    let text = std::fs::read_to_string(&result_path).map_err(|e| bad(&result_path, e.to_string()))?;
    let result: ResultFile = serde_json::from_str(&text).map_err(|e| bad(&result_path, e.to_string()))?;
    let names: Vec<&str> = result.parts.iter().map(|p| p.name.as_str()).collect();
    if names.is_empty() {
        return Err(bad(&result_path, "parts: empty"));
    }
    let r = result.base_pose.rotation;
    let rot = Mat3::from_cols_array(&[r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2]]);
    if !is_rotation(&rot) || !Vec3::from(result.base_pose.translation).is_finite() {
        return Err(bad(&result_path, "base_pose: rotation is not a rotation matrix or translation is not finite"));
    }
    let mut joints = Vec::new();
    for (i, j) in result.joints.iter().enumerate() {
        let at = |field: &str, why: String| bad(&result_path, format!("joints[{i}].{field}: {why}"));
        let index = |field: &str, name: &str| {
            names
                .iter()
                .position(|n| *n == name)
                .ok_or_else(|| at(field, format!("'{name}' is not one of the parts {names:?}")))
        };
        let (parent, child) = (index("parent", &j.parent)?, index("child", &j.child)?);
        let axis = Vec3::from(j.axis_canonical)
            .try_normalize()
            .ok_or_else(|| at("axis_canonical", "zero or not finite".into()))?;
        if !Vec3::from(j.origin_canonical).is_finite() {
            return Err(at("origin_canonical", "not finite".into()));
        }
        if !(j.limits[0].is_finite() && j.limits[1].is_finite() && j.limits[0] <= j.limits[1]) {
            return Err(at("limits", format!("{:?} is not a finite range", j.limits)));
        }
        let joint = Joint {
            name: j.name.clone(),
            kind: j.kind,
            parent,
            child,
            axis,
            origin: j.origin_canonical.into(),
            limits: j.limits,
        };
        if !joint.within_limits(j.state) {
            return Err(at("state", format!("{} is outside the limits {:?}", j.state, j.limits)));
        }
        joints.push(joint);
    }
    let glb = std::fs::metadata(&glb_path).map_err(|e| bad(&glb_path, e.to_string()))?;
    if glb.len() > MAX_GLB_BYTES {
        return Err(bad(&glb_path, format!("{} bytes, more than the {MAX_GLB_BYTES} the page inlines", glb.len())));
    }
    let glb = std::fs::read(&glb_path).map_err(|e| bad(&glb_path, e.to_string()))?;
    check_glb(&glb, &names, &result.joints, &joints).map_err(|why| bad(&glb_path, why))?;
    let (points, labels) = read_ply_points(&observed_path).map_err(|e| bad(&observed_path, e.to_string()))?;
    let labels =
        labels.ok_or_else(|| bad(&observed_path, "has no vertex property 'label' (the part of each point)"))?;
    if let Some((i, l)) = labels.iter().enumerate().find(|(_, l)| **l as usize >= names.len()) {
        return Err(bad(
            &observed_path,
            format!("vertex {i} has label {l}, but result.json has {} parts", names.len()),
        ));
    }
    if let Some(i) = points.iter().position(|p| !p.is_finite()) {
        return Err(bad(&observed_path, format!("vertex {i} is not finite")));
    }
    // Evenly strided: the same folder gives the same page.
    let keep: Vec<usize> = if points.len() <= MAX_POINTS {
        (0..points.len()).collect()
    } else {
        (0..MAX_POINTS).map(|i| i * points.len() / MAX_POINTS).collect()
    };
    let positions: Vec<u8> = keep.iter().flat_map(|&i| points[i].to_array()).flat_map(f32::to_le_bytes).collect();
    let point_labels: Vec<u8> = keep.iter().flat_map(|&i| (labels[i] as u16).to_le_bytes()).collect();
    let data = json!({
        "title": format!("kinediff: {}", result.category),
        "category": result.category,
        "glb": base64(&glb),
        "base_pose": { "rotation": result.base_pose.rotation, "translation": result.base_pose.translation },
        "parts": names.iter().enumerate().map(|(k, n)| json!({ "name": n, "color": part_color(k) })).collect::<Vec<_>>(),
        "joints": result.joints.iter().zip(&joints).map(|(j, jt)| json!({
            "name": j.name,
            "type": match j.kind { JointKind::Revolute => "revolute", JointKind::Prismatic => "prismatic" },
            "parent": j.parent,
            "child": j.child,
            "state": j.state,
            "limits": j.limits,
            "axis": jt.axis.to_array(),
            "origin": j.origin_canonical,
        })).collect::<Vec<_>>(),
        "points": {
            "total": points.len(),
            "shown": keep.len(),
            "positions": base64(&positions),
            "labels": base64(&point_labels),
        },
    });
    Ok(Scene { title: format!("kinediff: {}", result.category), data })
}

/// The page: the template with the data and the bundle inlined.
pub fn render_page(scene: &Scene) -> Result<String, ViewError> {
    // In a <script> element only "</script" (and "<!--") end or confuse the element; JSON holds
    // '<' only inside strings, where \u003c reads back as the same character.
    let data = serde_json::to_string(&scene.data)
        .map_err(|e| ViewError::Bad { path: PathBuf::from("viewer data"), why: e.to_string() })?
        .replace('<', "\\u003c");
    let title = escape_html(&scene.title);
    let mut page = String::with_capacity(TEMPLATE.len() + data.len() + BUNDLE.len());
    // Filled in order, so that nothing inlined is searched for the next slot.
    let mut rest = TEMPLATE;
    for (slot, value) in [
        ("@@GENERATOR@@", concat!("kinediff ", env!("CARGO_PKG_VERSION"))),
        ("@@TITLE@@", title.as_str()),
        ("@@TITLE@@", title.as_str()),
        ("@@DATA@@", data.as_str()),
        ("@@BUNDLE@@", BUNDLE),
    ] {
        let (head, tail) = rest.split_once(slot).expect("the template has every slot, in order (unit-tested)");
        page.push_str(head);
        page.push_str(value);
        rest = tail;
    }
    page.push_str(rest);
    Ok(page)
}

/// Checks object.glb against result.json: a binary glTF 2.0 whose nodes include every part by
/// name, each child below its joint's parent and placed at the joint's state (the layout of
/// geom::articulated_glb, which the page's sliders rely on).
fn check_glb(glb: &[u8], names: &[&str], spec: &[JointJson], joints: &[Joint]) -> Result<(), String> {
    let u32_at = |at: usize| glb.get(at..at + 4).map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]));
    if glb.get(0..4) != Some(b"glTF") || u32_at(4) != Some(2) {
        return Err("not a binary glTF 2.0 file (no 'glTF' header, version 2)".into());
    }
    if u32_at(8).map(|n| n as usize) != Some(glb.len()) {
        return Err(format!("the header's length {:?} is not the file's {} bytes", u32_at(8), glb.len()));
    }
    let doc = gltf::Gltf::from_slice(glb).map_err(|e| format!("not a readable binary glTF 2.0 file: {e}"))?;
    let nodes: Vec<gltf::Node> = doc.nodes().collect();
    let node_of = |name: &str| nodes.iter().position(|n| n.name() == Some(name));
    let mut index = Vec::with_capacity(names.len());
    for n in names {
        index.push(node_of(n).ok_or_else(|| format!("has no node named '{n}' (a part of result.json)"))?);
    }
    let parent_of = |i: usize| nodes.iter().position(|n| n.children().any(|c| c.index() == i));
    for (j, jt) in spec.iter().zip(joints) {
        let child = index[jt.child];
        if parent_of(child) != Some(index[jt.parent]) {
            return Err(format!("node '{}' is not a child of node '{}' (joint '{}')", j.child, j.parent, j.name));
        }
        let gltf::scene::Transform::Decomposed { translation, rotation, .. } = nodes[child].transform() else {
            return Err(format!("node '{}' is placed by a matrix, not by a rotation and translation", j.child));
        };
        let (rot, trans) = (Quat::from_array(rotation), Vec3::from_array(translation));
        let want = jt.transform(j.state);
        let rot_err =
            (Mat3::from_quat(rot.normalize()) - want.rot).to_cols_array().iter().fold(0.0f32, |a, b| a.max(b.abs()));
        if rot_err > 1e-3 || trans.distance(want.trans) > 1e-4 {
            return Err(format!(
                "node '{}' is not placed at joint '{}''s state {} (the page moves parts by result.json's joints)",
                j.child, j.name, j.state
            ));
        }
    }
    Ok(())
}

fn is_rotation(m: &Mat3) -> bool {
    let err = (m.transpose() * *m - Mat3::IDENTITY).to_cols_array().iter().fold(0.0f32, |a, b| a.max(b.abs()));
    m.is_finite() && err < 1e-3 && m.determinant() > 0.0
}

fn escape_html(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Standard base64 with padding (RFC 4648), as the page's `atob` reads it.
fn base64(bytes: &[u8]) -> String {
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD.encode(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_rfc_4648() {
        for (raw, enc) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(raw.as_bytes()), enc);
        }
        assert_eq!(base64(&[0xfb, 0xff]), "+/8=");
    }

    /// The template has its slots in order and the bundle cannot end its <script> early.
    #[test]
    fn the_page_inlines_everything_and_escapes_script_ends() {
        let scene = Scene { title: "a <b> & c".into(), data: json!({ "name": "</script><!--" }) };
        let page = render_page(&scene).unwrap();
        assert!(!page.contains("@@"), "a slot was left unfilled");
        assert!(page.contains("a &lt;b&gt; &amp; c"));
        assert!(page.contains(r#"{"name":"\u003c/script>\u003c!--"}"#));
        assert_eq!(page.matches("</script").count(), 2, "only the two script elements' own ends");
        let lower = BUNDLE.to_ascii_lowercase();
        assert!(!lower.contains("</script") && !lower.contains("<!--"), "the bundle would end its <script> early");
        assert!(BUNDLE.contains("SPDX-License-Identifier: MIT"), "three.js' licence comment is kept");
    }
}
