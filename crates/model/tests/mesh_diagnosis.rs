//! The shape prior's diagnosis tools on a tiny generated laptop: the mesher's floor (the ground
//! truth meshed at our settings) and the audit of the stored SDF targets.

mod common;
use common::*;
use kinediff_data::dataset::{Silent, Split};
use kinediff_model::MeshConfig;
use kinediff_model::eval::data_audit::{AuditOptions, audit_dataset};
use kinediff_model::eval::floor::{FloorOptions, eval_floor};

fn dataset() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    small_dataset(dir.path(), "laptop", (2, 1, 1, 5), 4000, 3000);
    dir
}

fn floor(data: &std::path::Path, mesh: MeshConfig, thicken: f32) -> kinediff_model::eval::floor::FloorReport {
    let opts = FloorOptions {
        data: data.to_path_buf(),
        split: Split::Train,
        max_instances: Some(1),
        mesh,
        samples: 5000,
        seed: 0,
        thicken,
    };
    eval_floor(&opts, &Silent).unwrap()
}

#[test]
fn the_ground_truth_meshes_into_watertight_single_body_parts_close_to_the_true_surface() {
    let data = dataset();
    let closed = floor(data.path(), MeshConfig::closed(), 0.0);
    let s = &closed.summary;
    assert_eq!(s.shapes, 1);
    assert_eq!(s.parts.meshes, 2, "one mesh per laptop part");
    assert_eq!(s.parts.watertight, 1.0, "{s:?}");
    assert_eq!(s.parts.bodies, 1.0, "{s:?}");
    assert!(s.part_evaluations > 0.0 && (s.part_evaluations as u64) < closed.dense_256_evaluations / 50);

    let split = floor(data.path(), MeshConfig::default(), 0.0);
    assert!(split.summary.parts.open_edges > 0.0, "split part meshes are open where the parts meet");
    // At these sample counts sampling alone gives a CD-w L2 x1000 near 0.7; a surface off by a
    // whole fine cell adds about 0.5. The closed parts stay as close as the split object.
    let (cd, cd_split) = (s.cd_w.expect("a mesh").l2, split.summary.cd_w.expect("a mesh").l2);
    assert!(cd < 1.5 && cd < cd_split + 0.25, "floor CD-w L2 {cd} (split object {cd_split})");
}

#[test]
fn thickening_the_shells_moves_the_surface_outward() {
    let data = dataset();
    let exact = floor(data.path(), MeshConfig::closed(), 0.0).summary.cd_w.unwrap().l2;
    // Two fine cells of thickening: every wall stands out by that much.
    let cell = MeshConfig::default().fine_cell();
    let thick = floor(data.path(), MeshConfig::closed(), 2.0 * cell).summary.cd_w.unwrap().l2;
    assert!(thick > exact * 2.0, "thickened {thick} against exact {exact}");
}

#[test]
fn the_audit_finds_the_stored_signs_right_and_the_lid_thinner_than_two_cells() {
    let data = dataset();
    let cell = MeshConfig::default().fine_cell();
    let opts = AuditOptions {
        data: data.path().to_path_buf(),
        max_states: None,
        near: 0.05,
        checks: 300,
        thickness_points: 200,
        finest_cell: cell,
        seed: 0,
    };
    let r = audit_dataset(&opts, &Silent).unwrap();
    assert_eq!(r.states, 2);
    assert_eq!(r.parts.len(), 2);
    assert!(r.inside_share > 0.0 && r.inside_share < 0.5, "{}", r.inside_share);
    for p in &r.parts {
        assert!(p.sign_checked > 100, "{}: {} checked", p.name, p.sign_checked);
        assert_eq!(p.sign_disagreements, 0, "{}: the generator's signs are exact", p.name);
        assert!(p.thickness_median > 0.0 && p.thickness_p05 <= p.thickness_median, "{p:?}");
    }
    let lid = r.parts.iter().find(|p| p.name == "lid").expect("a lid");
    assert!(lid.thinner_than_two_cells > 0.5, "the laptop lid is a thin slab: {lid:?}");
}
