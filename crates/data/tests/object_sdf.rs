//! The analytic object SDF against the mesh SDF of its own tessellation.

use glam::Vec3;
use kinediff_data::Category;
use kinediff_geom::mesh_sdf::{MeshSdf, SignMode};
use rand::{Rng, SeedableRng};

#[test]
fn object_sdf_matches_the_mesh_sdf_of_its_tessellation() {
    for cat in Category::ALL {
        let obj = cat.instance(21).unwrap();
        let q: Vec<f32> = obj.tree().joints.iter().map(|j| j.limits[0] + 0.4 * (j.limits[1] - j.limits[0])).collect();
        let st = obj.at_state(&q).unwrap();
        for (k, mesh) in st.part_meshes().iter().enumerate() {
            // A part is a soup of overlapping closed solids: winding numbers give its inside.
            let msdf = MeshSdf::with_sign_mode(mesh, SignMode::WindingNumber).unwrap();
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(k as u64);
            let (lo, hi) = mesh.bounds().unwrap();
            let pad = Vec3::splat(0.02);
            let (mut checked, mut sign_ok) = (0, 0);
            for _ in 0..300 {
                let p = Vec3::new(
                    rng.random_range(lo.x - pad.x..hi.x + pad.x),
                    rng.random_range(lo.y - pad.y..hi.y + pad.y),
                    rng.random_range(lo.z - pad.z..hi.z + pad.z),
                );
                let a = st.part_sdf(k, p);
                let m = msdf.signed_distance(p);
                if a > 0.0 {
                    // Outside a union, the distance to the union is the distance to the soup.
                    assert!((a - m).abs() < 2e-4, "{cat} part {k} at {p}: analytic {a} vs mesh {m}");
                }
                if a.abs() > 1e-3 {
                    checked += 1;
                    sign_ok += (a.signum() == m.signum()) as usize;
                }
            }
            assert_eq!(sign_ok, checked, "{cat} part {k}: signs differ at {} of {checked} points", checked - sign_ok);
        }
    }
}
