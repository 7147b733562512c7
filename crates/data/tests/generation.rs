//! Dataset generation: ground truth consistency, determinism, and refusal of bad input.

use glam::Vec3;
use kinediff_data::Category;
use kinediff_data::dataset::{Existing, GenerateConfig, Manifest, Silent, generate};
use kinediff_data::surface::sample_surface;
use kinediff_data::view::{ViewConfig, render_view};
use rand::SeedableRng;
use std::path::Path;

fn tiny(category: &str, seed: u64) -> GenerateConfig {
    let mut cfg = GenerateConfig::new(category, 3, 3, 1, seed);
    cfg.sdf.count = 3000;
    cfg.surface_samples = 2000;
    cfg
}

#[test]
fn rendered_points_lie_on_the_surface_with_the_right_part() {
    for cat in Category::ALL {
        let obj = cat.instance(11).unwrap();
        let q: Vec<f32> = obj.tree().joints.iter().map(|j| j.limits[0] + 0.7 * (j.limits[1] - j.limits[0])).collect();
        let st = obj.at_state(&q).unwrap();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let surface = sample_surface(&st, 4000, &mut rng).unwrap();
        let view = render_view(&st, &surface, cat.view_range(), &ViewConfig::default(), &mut rng).unwrap();
        assert!(view.points.len() > 500, "{cat}: only {} points", view.points.len());
        assert!(view.visible_ratio > 0.05 && view.visible_ratio < 0.9, "{cat}: visible ratio {}", view.visible_ratio);
        let to_canonical = view.viewpoint.base_pose.inverse();
        let (mut agree, mut n) = (0usize, 0usize);
        for (p, &label) in view.points.iter().zip(&view.labels).step_by(7) {
            let c = to_canonical.apply(*p);
            let own = st.part_sdf(label as usize, c);
            assert!(own.abs() < 3e-4, "{cat}: point {c} of part {label} is {own} m off its part's surface");
            let (d, l) = st.sdf(c);
            assert!(d.abs() < 3e-4, "{cat}: point {c} is {d} m off the surface");
            agree += (l == label) as usize;
            n += 1;
        }
        // Contacts between parts make the label ambiguous on a thin seam only.
        assert!(agree as f32 / n as f32 > 0.97, "{cat}: labels agree on {agree}/{n}");
        // Ground-truth joints in the camera frame are the canonical ones moved by the base pose.
        for (jc, j) in view.joints.iter().zip(&obj.tree().joints) {
            assert!((to_canonical.apply(jc.origin) - j.origin).length() < 1e-4);
            assert!((to_canonical.apply_vector(jc.axis) - j.axis).length() < 1e-5);
        }
    }
}

#[test]
fn surface_samples_are_on_the_outer_surface() {
    let obj = Category::Laptop.instance(2).unwrap();
    let st = obj.at_state(&[1.0]).unwrap();
    let s = sample_surface(&st, 3000, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1)).unwrap();
    let mut outward = 0;
    for (p, n) in s.points.iter().zip(&s.normals) {
        assert!(st.sdf(*p).0.abs() < 2e-4);
        // A step outside along the normal leaves the object, except on seams where two solids
        // meet within the sampling tolerance.
        outward += (st.sdf(*p + *n * 5e-4).0 > 0.0) as usize;
    }
    assert!(
        outward as f32 > 0.995 * s.points.len() as f32,
        "only {outward} of {} normals point outward",
        s.points.len()
    );
}

fn files_of(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push((p.strip_prefix(dir).unwrap().display().to_string(), std::fs::read(&p).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn same_seed_gives_a_byte_identical_dataset_and_another_seed_differs() {
    let tmp = tempfile::tempdir().unwrap();
    let (a, b, c) = (tmp.path().join("a"), tmp.path().join("b"), tmp.path().join("c"));
    generate(&tiny("scissors", 4), &a, Existing::Refuse, &Silent).unwrap();
    // A different thread count must not change a byte.
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    pool.install(|| generate(&tiny("scissors", 4), &b, Existing::Refuse, &Silent)).unwrap();
    let (fa, fb) = (files_of(&a), files_of(&b));
    assert_eq!(fa.len(), fb.len());
    for ((na, da), (nb, db)) in fa.iter().zip(&fb) {
        assert_eq!(na, nb);
        assert!(da == db, "{na} differs between two runs with the same seed");
    }
    let m1 = generate(&tiny("scissors", 5), &c, Existing::Refuse, &Silent).unwrap();
    let m0 = Manifest::load(&a).unwrap();
    let params = |dir: &Path, m: &Manifest| std::fs::read_to_string(dir.join(&m.instances[0].object)).unwrap();
    assert_ne!(params(&a, &m0), params(&c, &m1), "another seed drew the same instance");
    assert_eq!(m0.instances.iter().filter(|i| i.split == kinediff_data::dataset::Split::Test).count(), 1);
    assert!(m0.instances[0].states.iter().any(|s| s.heldout) && m0.instances[0].states.iter().any(|s| !s.heldout));
    let report = kinediff_data::inspect::inspect(&a).unwrap();
    assert!(report.problems.is_empty(), "{:?}", report.problems);
}

/// The bench's sensor-noise suite takes the pretrained KA-VAE, whose training reads only the
/// SDF samples and surface clouds: the noise must change the views and nothing else.
#[test]
fn sensor_noise_changes_the_views_and_leaves_the_samples_byte_identical() {
    let tmp = tempfile::tempdir().unwrap();
    let (clean, noisy) = (tmp.path().join("clean"), tmp.path().join("noisy"));
    let mut cfg = tiny("stapler", 3);
    cfg.instances = 2;
    cfg.states = 2;
    generate(&cfg, &clean, Existing::Refuse, &Silent).unwrap();
    cfg.view.noise = Some(kinediff_data::sensor_noise::SensorNoise::default());
    generate(&cfg, &noisy, Existing::Refuse, &Silent).unwrap();
    let (fc, fn_) = (files_of(&clean), files_of(&noisy));
    assert_eq!(fc.iter().map(|f| &f.0).collect::<Vec<_>>(), fn_.iter().map(|f| &f.0).collect::<Vec<_>>());
    let (mut samples, mut views_differ) = (0, 0);
    for ((name, a), (_, b)) in fc.iter().zip(&fn_) {
        // A state's `.state.json` lists its views (with their point counts), so it may differ.
        if name.starts_with("samples") && name.ends_with(".npz") || name.starts_with("objects") {
            assert!(a == b, "{name} differs with the sensor noise on");
            samples += 1;
        } else if name.starts_with("views") && name.ends_with(".depth.png") {
            views_differ += (a != b) as usize;
        }
    }
    assert!(samples >= 8, "only {samples} sample files compared");
    assert!(views_differ > 0, "the noise changed no depth image");
}

#[test]
fn held_out_states_lie_in_the_held_out_bands() {
    let tmp = tempfile::tempdir().unwrap();
    let mut cfg = tiny("drawer", 1);
    cfg.states = 8;
    cfg.views = 1;
    cfg.sdf.count = 500;
    cfg.surface_samples = 500;
    let m = generate(&cfg, tmp.path(), Existing::Refuse, &Silent).unwrap();
    for inst in &m.instances {
        assert_eq!(inst.states.iter().filter(|s| s.heldout).count(), 2);
        // Limits are per instance (a drawer slides by a share of its own depth).
        let info: kinediff_data::ObjectInfo = kinediff_data::files::read_json(&tmp.path().join(&inst.object)).unwrap();
        for s in &inst.states {
            for (q, j) in s.q.iter().zip(&info.tree.joints) {
                let u = (q - j.limits[0]) / (j.limits[1] - j.limits[0]);
                let inside = cfg.heldout_bands.iter().any(|b| u >= b[0] - 1e-5 && u <= b[1] + 1e-5);
                assert_eq!(inside, s.heldout, "state {q} (u = {u}) held-out = {}", s.heldout);
            }
        }
    }
}

#[test]
fn sdf_files_follow_the_asdf_layout() {
    let tmp = tempfile::tempdir().unwrap();
    let m = generate(&tiny("laptop", 9), tmp.path(), Existing::Refuse, &Silent).unwrap();
    let st = &m.instances[0].states[0];
    let path = tmp.path().join(&st.sdf);
    let mut npz = kinediff_data::files::open_npz(&path).unwrap();
    let pos = kinediff_data::files::npz_array::<f32>(&mut npz, &path, "pos").unwrap();
    let parts = kinediff_data::files::npz_array::<f32>(&mut npz, &path, "pos_parts").unwrap();
    let neg = kinediff_data::files::npz_array::<f32>(&mut npz, &path, "neg").unwrap();
    assert_eq!(pos.shape()[0] + neg.shape()[0], 3000);
    assert!(neg.shape()[0] > 100, "too few inside samples: {}", neg.shape()[0]);
    for (row, prow) in pos.outer_iter().zip(parts.outer_iter()) {
        let min = prow.iter().copied().fold(f32::INFINITY, f32::min);
        assert!((min - row[3]).abs() < 1e-6 && row[3] > 0.0);
        assert_eq!(prow.iter().position(|v| *v == min).unwrap() as f32, row[4]);
        assert!(Vec3::new(row[0], row[1], row[2]).length() < 1.5);
    }
}

#[test]
fn bad_input_is_refused_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("ds");
    let err = generate(&tiny("toaster", 1), &out, Existing::Refuse, &Silent).unwrap_err().to_string();
    assert!(err.contains("toaster") && err.contains("laptop") && err.contains("cutter"), "{err}");
    assert!(!out.exists());
    for field in ["instances", "states", "views"] {
        let mut cfg = tiny("laptop", 1);
        match field {
            "instances" => cfg.instances = 0,
            "states" => cfg.states = 0,
            _ => cfg.views = 0,
        }
        let err = generate(&cfg, &out, Existing::Refuse, &Silent).unwrap_err().to_string();
        assert!(err.contains(field), "{err}");
        assert!(!out.exists());
    }
    let obj = Category::Laptop.instance(0).unwrap();
    let err = obj.at_state(&[4.0]).unwrap_err().to_string();
    assert!(err.contains("outside its limits"), "{err}");
    // A non-empty folder is refused without --force, and left untouched.
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let err = generate(&tiny("laptop", 1), &out, Existing::Refuse, &Silent).unwrap_err().to_string();
    assert!(err.contains("not empty"), "{err}");
    assert_eq!(std::fs::read_dir(&out).unwrap().count(), 1);
}

#[test]
fn an_interrupted_run_resumes_to_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let (full, part) = (tmp.path().join("full"), tmp.path().join("part"));
    let cfg = tiny("box", 3);
    generate(&cfg, &full, Existing::Refuse, &Silent).unwrap();
    generate(&cfg, &part, Existing::Refuse, &Silent).unwrap();
    // Simulate a run killed before the end: manifest and some states gone.
    std::fs::remove_file(part.join("manifest.json")).unwrap();
    std::fs::remove_file(part.join("samples/i0001_s02.state.json")).unwrap();
    std::fs::remove_file(part.join("samples/i0001_s02.sdf.npz")).unwrap();
    assert!(Manifest::load(&part).unwrap_err().to_string().contains("--resume"));
    generate(&cfg, &part, Existing::Resume, &Silent).unwrap();
    assert_eq!(files_of(&full), files_of(&part));
    // Resuming with other settings is refused.
    let mut other = cfg.clone();
    other.seed = 99;
    assert!(
        generate(&other, &part, Existing::Resume, &Silent).unwrap_err().to_string().contains("different configuration")
    );
}
