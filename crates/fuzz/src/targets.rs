//! The readers fuzzed: every file a user feeds kinediff, each with valid seed files built here
//! and the library calls a command makes on it.

use glam::Vec3;
use kinediff_data::dataset::{Existing, GenerateConfig, Manifest, Silent, generate};
use kinediff_recon::observation::{PinholeParams, read_observation};
use std::path::{Path, PathBuf};

/// A file format kinediff reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, clap::ValueEnum)]
pub enum Reader {
    /// Point clouds and meshes (`reconstruct --input`, `generate --from`, URDF meshes).
    Ply,
    /// Meshes of imported URDF objects.
    Obj,
    /// Clouds and depth images.
    Npy,
    /// Clouds (`points`, or the only array) and dataset arrays.
    Npz,
    /// Plain-text clouds (`.xyz`).
    Xyz,
    /// 16-bit depth images.
    DepthPng,
    /// Object masks of depth images.
    MaskPng,
    /// PartNet-Mobility objects (`data generate --urdf`).
    Urdf,
    /// Run configs (`--config`).
    Toml,
    /// Checkpoint headers (`--model`, `--models`, `--resume`).
    Checkpoint,
    /// Dataset manifests (`--data`, `data inspect`, `data preview`).
    Manifest,
}

impl Reader {
    /// Every reader.
    pub const ALL: [Reader; 11] = [
        Reader::Ply,
        Reader::Obj,
        Reader::Npy,
        Reader::Npz,
        Reader::Xyz,
        Reader::DepthPng,
        Reader::MaskPng,
        Reader::Urdf,
        Reader::Toml,
        Reader::Checkpoint,
        Reader::Manifest,
    ];

    /// The name used on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Reader::Ply => "ply",
            Reader::Obj => "obj",
            Reader::Npy => "npy",
            Reader::Npz => "npz",
            Reader::Xyz => "xyz",
            Reader::DepthPng => "depth-png",
            Reader::MaskPng => "mask-png",
            Reader::Urdf => "urdf",
            Reader::Toml => "toml",
            Reader::Checkpoint => "checkpoint",
            Reader::Manifest => "manifest",
        }
    }

    /// The file name a case is written to.
    pub fn file_name(self) -> &'static str {
        match self {
            Reader::Ply => "input.ply",
            Reader::Obj => "input.obj",
            Reader::Npy => "input.npy",
            Reader::Npz => "input.npz",
            Reader::Xyz => "input.xyz",
            Reader::DepthPng => "depth.png",
            Reader::MaskPng => "mask.png",
            Reader::Urdf => "object.urdf",
            Reader::Toml => "config.toml",
            Reader::Checkpoint => "checkpoint/header.json",
            Reader::Manifest => "dataset/manifest.json",
        }
    }

    /// The size of the PNG seeds' images.
    const IMAGE: (u32, u32) = (40, 30);

    /// A fresh working folder with the files the reader's cases need beside them (meshes of
    /// the URDF, the checkpoint's config, the dataset's other files) and the valid seed files.
    pub fn setup(self, dir: &Path) -> anyhow::Result<Vec<Vec<u8>>> {
        let tmp = dir.join("seeds");
        std::fs::create_dir_all(&tmp)?;
        let cube = kinediff_geom::primitive::Primitive::Cuboid { half: Vec3::new(0.2, 0.1, 0.3), round: 0.0 }.mesh();
        let cloud: Vec<Vec3> = (0..60).map(|i| Vec3::new(i as f32 * 0.01, (i % 7) as f32 * 0.02, 0.8)).collect();
        let read = |p: &Path| std::fs::read(p);
        Ok(match self {
            Reader::Ply => {
                let (a, b) = (tmp.join("a.ply"), tmp.join("b.ply"));
                kinediff_geom::mesh_io::write_ply(&a, &cube, Some(&vec![[200, 10, 10]; cube.vertices.len()]))?;
                let labels: Vec<u32> = (0..cloud.len() as u32).map(|i| i % 2).collect();
                kinediff_geom::mesh_io::write_point_cloud_ply(&b, &cloud, None, Some(&labels))?;
                let ascii = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n\
                    element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
                vec![read(&a)?, read(&b)?, ascii.as_bytes().to_vec()]
            }
            Reader::Obj => {
                let a = tmp.join("a.obj");
                kinediff_geom::mesh_io::write_obj(&a, &cube)?;
                let quads = "# quads, normals, texture coordinates, groups\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n\
                    g top\nf 1/1/1 2/1/1 3/1/1 4/1/1\no other\nv 0 0 1\nf -1 1 2\n";
                vec![read(&a)?, quads.as_bytes().to_vec()]
            }
            Reader::Npy => {
                let rows = ndarray::Array2::from_shape_fn((cloud.len(), 3), |(i, k)| cloud[i][k]);
                let (a, b, c) = (tmp.join("a.npy"), tmp.join("b.npy"), tmp.join("c.npy"));
                ndarray_npy::write_npy(&a, &rows)?;
                ndarray_npy::write_npy(&b, &rows.t().mapv(f64::from))?;
                let (w, h) = Self::IMAGE;
                ndarray_npy::write_npy(&c, &ndarray::Array2::<f32>::from_elem((h as usize, w as usize), 0.9))?;
                vec![read(&a)?, read(&b)?, read(&c)?]
            }
            Reader::Npz => {
                let rows = ndarray::Array2::from_shape_fn((cloud.len(), 3), |(i, k)| cloud[i][k] as f64);
                let labels = ndarray::Array1::from_iter((0..cloud.len()).map(|i| (i % 2) as u8));
                let mut out = Vec::new();
                for (name, deflate) in [("a.npz", true), ("b.npz", false)] {
                    let p = tmp.join(name);
                    let method = if deflate { zip::CompressionMethod::Deflated } else { zip::CompressionMethod::Stored };
                    let opts = zip::write::SimpleFileOptions::default().compression_method(method);
                    let mut w = ndarray_npy::NpzWriter::new_with_options(std::fs::File::create(&p)?, opts);
                    w.add_array("points", &rows)?;
                    w.add_array("labels", &labels)?;
                    w.finish()?;
                    out.push(read(&p)?);
                }
                out
            }
            Reader::Xyz => vec![
                cloud.iter().map(|p| format!("{} {} {}\n", p.x, p.y, p.z)).collect::<String>().into_bytes(),
                b"# comment\n0, 0, 1\n0.1\t0.2\t1.1 0.5\n".to_vec(),
            ],
            Reader::DepthPng | Reader::MaskPng => {
                let (w, h) = Self::IMAGE;
                let depth: Vec<f32> = (0..w * h).map(|i| if i % 3 == 0 { 0.0 } else { 0.8 + (i % 11) as f32 * 0.01 }).collect();
                let d = tmp.join("depth.png");
                kinediff_data::files::write_depth_png(&d, &depth, w, h)?;
                let m = tmp.join("mask.png");
                let mask = image::GrayImage::from_fn(w, h, |x, y| image::Luma([if (x + y) % 2 == 0 { 255 } else { 0 }]));
                mask.save(&m)?;
                // The mask's cases pair with this valid depth image.
                std::fs::copy(&d, dir.join("depth-for-mask.png"))?;
                if self == Reader::DepthPng { vec![read(&d)?] } else { vec![read(&m)?] }
            }
            Reader::Urdf => {
                kinediff_geom::mesh_io::write_obj(dir.join("part.obj"), &cube)?;
                vec![TOY_URDF.as_bytes().to_vec(), MESH_URDF.as_bytes().to_vec()]
            }
            Reader::Toml => vec![TINY_TOML.as_bytes().to_vec(), CPU_TOML.as_bytes().to_vec()],
            Reader::Checkpoint => {
                let ck = dir.join("checkpoint");
                std::fs::create_dir_all(&ck)?;
                std::fs::write(ck.join("config.toml"), LAPTOP_VAE_CONFIG)?;
                vec![LAPTOP_VAE_HEADER.as_bytes().to_vec()]
            }
            Reader::Manifest => {
                let ds = dir.join("dataset");
                let mut cfg = GenerateConfig::new("laptop", 2, 1, 1, 1);
                cfg.sdf.count = 100;
                cfg.surface_samples = 300;
                let i = &mut cfg.view.intrinsics;
                (i.width, i.height, i.fx, i.fy, i.cx, i.cy) = (64, 48, 60.0, 60.0, 32.0, 24.0);
                generate(&cfg, &ds, Existing::Refuse, &Silent)?;
                vec![read(&ds.join("manifest.json"))?]
            }
        })
    }

    /// Runs the reader on the case just written to `dir/`[`Self::file_name`]; `Err` is a
    /// refusal (what the reader should do with a bad file), a panic or an abort a crash.
    pub fn run(self, dir: &Path, case: u64) -> Result<(), String> {
        let path: PathBuf = dir.join(self.file_name());
        let k: PinholeParams = "50,50,20,15".parse().map_err(|e: String| e)?;
        match self {
            Reader::Ply => {
                let a = kinediff_geom::mesh_io::read_ply_points(&path).map(|_| ()).map_err(|e| e.to_string());
                let b = kinediff_geom::mesh_io::read_ply(&path).map(|_| ()).map_err(|e| e.to_string());
                let c = read_observation(&path, None, None).map(|_| ()).map_err(|e| e.to_string());
                a.and(b).and(c)
            }
            Reader::Obj => kinediff_geom::mesh_io::read_obj(&path).map(|_| ()).map_err(|e| e.to_string()),
            Reader::Npy => {
                // Odd cases with intrinsics: a depth image when its shape is one.
                let intr = (case % 2 == 1).then_some(k);
                read_observation(&path, intr, None).map(|_| ()).map_err(|e| e.to_string())
            }
            Reader::Npz => {
                let a = kinediff_data::cloud_io::read_point_cloud(&path).map(|_| ()).map_err(|e| e.to_string());
                let b = kinediff_data::files::open_npz(&path)
                    .and_then(|mut z| kinediff_data::files::npz_array::<u8>(&mut z, &path, "labels"))
                    .map(|_| ())
                    .map_err(|e| e.to_string());
                a.and(b)
            }
            Reader::Xyz => read_observation(&path, None, None).map(|_| ()).map_err(|e| e.to_string()),
            Reader::DepthPng => read_observation(&path, Some(k), None).map(|_| ()).map_err(|e| e.to_string()),
            Reader::MaskPng => {
                read_observation(&dir.join("depth-for-mask.png"), Some(k), Some(&path)).map(|_| ()).map_err(|e| e.to_string())
            }
            Reader::Urdf => kinediff_data::urdf::load_urdf(&path, None).map(|_| ()).map_err(|e| e.to_string()),
            Reader::Toml => {
                let text = String::from_utf8_lossy(&std::fs::read(&path).map_err(|e| e.to_string())?).into_owned();
                let cfg = kinediff_model::RunConfig::from_toml(&text, &path).map_err(|e| e.to_string())?;
                cfg.for_category("box").map(|_| ()).map_err(|e| e.to_string())
            }
            Reader::Checkpoint => {
                let kinds = [kinediff_model::training::model_kind::KA_VAE_KIND];
                kinediff_model::training::checkpoint::read_checkpoint_info(&dir.join("checkpoint"), &kinds)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            }
            Reader::Manifest => {
                let ds = dir.join("dataset");
                let m = Manifest::load(&ds).map_err(|e| e.to_string())?;
                let _ = m.views().count();
                kinediff_data::inspect::inspect(&ds).map(|_| ()).map_err(|e| e.to_string())
            }
        }
    }

    /// The bytes a case writes: PNG chunk checksums fixed in half the cases, so that most
    /// reach the decoder.
    pub fn case_bytes(self, input: &[u8], case: u64) -> Vec<u8> {
        let mut b = input.to_vec();
        if matches!(self, Reader::DepthPng | Reader::MaskPng) && case % 2 == 0 {
            crate::mutate::fix_png_crcs(&mut b);
        }
        b
    }

    /// Writes a case where [`Self::run`] reads it.
    pub fn write_case(self, dir: &Path, input: &[u8], case: u64) -> std::io::Result<()> {
        std::fs::write(dir.join(self.file_name()), self.case_bytes(input, case))
    }
}

/// `configs/tiny.toml`.
pub const TINY_TOML: &str = include_str!("../../../configs/tiny.toml");
/// `configs/cpu.toml`.
pub const CPU_TOML: &str = include_str!("../../../configs/cpu.toml");
/// The committed laptop KA-VAE's header.
pub const LAPTOP_VAE_HEADER: &str = include_str!("../../../models/laptop/vae/header.json");
/// Its config.
pub const LAPTOP_VAE_CONFIG: &str = include_str!("../../../models/laptop/vae/config.toml");

/// Two boxes on a hinge.
pub const TOY_URDF: &str = r#"<?xml version="1.0"?>
<robot name="toy">
  <link name="base"/>
  <link name="body"><visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.4 0.1 0.3"/></geometry></visual></link>
  <link name="lid"><visual><origin xyz="0 0.06 0"/><geometry><cylinder radius="0.05" length="0.3"/></geometry></visual></link>
  <joint name="fix" type="fixed"><parent link="base"/><child link="body"/></joint>
  <joint name="hinge" type="revolute"><parent link="body"/><child link="lid"/><origin xyz="0 0 -0.15"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5"/></joint>
</robot>
"#;

/// A mesh link and a prismatic joint (the mesh `part.obj` lies beside the URDF).
pub const MESH_URDF: &str = r#"<robot name="drawer">
  <link name="cabinet"><visual><geometry><mesh filename="part.obj" scale="1 1 1"/></geometry></visual></link>
  <link name="drawer"><visual><origin xyz="0 0 0.1"/><geometry><mesh filename="package://x/part.obj" scale="0.5 0.5 0.5"/></geometry></visual></link>
  <joint name="slide" type="prismatic"><parent link="cabinet"/><child link="drawer"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.2" effort="1" velocity="1"/></joint>
</robot>
"#;
