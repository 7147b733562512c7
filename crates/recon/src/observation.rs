//! The observed cloud of a reconstruction, in the camera frame (metres, OpenCV axes): a point
//! cloud file, or a depth image back-projected with the camera intrinsics and an optional mask.

use crate::error::{ReconError, Result};
use glam::Vec3;
use kinediff_data::camera::Intrinsics;
use kinediff_data::cloud_io::{ArrayLayout, CLOUD_ARRAY_RULE, classify};
use kinediff_data::numpy::{open_regular, read_header, read_npy};
use std::path::Path;

/// Pinhole numbers given on the command line (`fx,fy,cx,cy`, pixels).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PinholeParams {
    /// Focal length along x.
    pub fx: f32,
    /// Focal length along y.
    pub fy: f32,
    /// Principal point x.
    pub cx: f32,
    /// Principal point y.
    pub cy: f32,
}

impl std::str::FromStr for PinholeParams {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let v: Vec<f32> = s
            .split(',')
            .map(|x| x.trim().parse::<f32>().map_err(|_| format!("'{x}' is not a number")))
            .collect::<std::result::Result<_, _>>()?;
        match v[..] {
            [fx, fy, cx, cy] if fx > 0.0 && fy > 0.0 && cx.is_finite() && cy.is_finite() => Ok(Self { fx, fy, cx, cy }),
            [_, _, _, _] => Err(format!("intrinsics '{s}': fx and fy must be positive, cx and cy finite")),
            _ => Err(format!("intrinsics '{s}': expected four numbers fx,fy,cx,cy")),
        }
    }
}

/// True for a depth image file: a `.png`, or an `.npy` whose shape is a depth image's by
/// [`CLOUD_ARRAY_RULE`] (rank 2, both sides above 16); only the header is read.
pub fn is_depth_image(path: &Path) -> Result<bool> {
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase()).unwrap_or_default();
    match ext.as_str() {
        "png" => Ok(true),
        "npy" => {
            let f = open_regular(path)?;
            let total = f.metadata().map_err(|e| ReconError::io(path, e))?.len();
            let header = read_header(&mut std::io::BufReader::new(f), total).map_err(|e| ReconError::input(path, e))?;
            Ok(matches!(classify(&header.shape), ArrayLayout::DepthImage { .. }))
        }
        _ => Ok(false),
    }
}

/// A depth image as metres, row-major, with its size: a 16-bit PNG in millimetres, or a float
/// NPY array `[H, W]` in metres. Zero, negative and non-finite depths mean "no return".
pub fn read_depth(path: &Path) -> Result<(Vec<f32>, u32, u32)> {
    if !path.is_file() {
        return Err(ReconError::input(path, "no such file"));
    }
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase()).unwrap_or_default();
    match ext.as_str() {
        "png" => Ok(kinediff_data::files::read_depth_png(path)?),
        "npy" => {
            let a = read_npy(path)?;
            a.require_float().map_err(|e| ReconError::input(path, format!("a depth NPY {e}")))?;
            let ArrayLayout::DepthImage { height, width } = classify(&a.shape) else {
                return Err(ReconError::input(
                    path,
                    format!("shape {:?} is not a depth image ({CLOUD_ARRAY_RULE})", a.shape),
                ));
            };
            let (w, h) = (u32::try_from(width), u32::try_from(height));
            let (Ok(w), Ok(h)) = (w, h) else {
                return Err(ReconError::input(path, format!("a {height}x{width} depth image is too large")));
            };
            Ok((a.to_f32(), w, h))
        }
        _ => Err(ReconError::input(path, format!("unknown depth-image extension '.{ext}' (use a 16-bit .png in mm or a .npy in m)"))),
    }
}

/// A mask image (any PNG; non-zero = object) of `w x h` pixels.
pub fn read_mask(path: &Path, w: u32, h: u32) -> Result<Vec<bool>> {
    let img = kinediff_data::files::open_png(path)
        .map_err(|e| ReconError::input(path, format!("not a readable mask image: {e}")))?
        .into_luma8();
    if img.dimensions() != (w, h) {
        return Err(ReconError::input(
            path,
            format!("the mask is {}x{} but the depth image {w}x{h}", img.width(), img.height()),
        ));
    }
    Ok(img.into_raw().into_iter().map(|v| v > 0).collect())
}

/// Back-projects a depth image (metres) through `intr`, keeping pixels inside `mask`.
pub fn depth_to_points(depth: &[f32], intr: &Intrinsics, mask: Option<&[bool]>) -> Vec<Vec3> {
    let w = intr.width as usize;
    depth
        .iter()
        .enumerate()
        .filter(|(i, d)| d.is_finite() && **d > 0.0 && mask.is_none_or(|m| m[*i]))
        .map(|(i, d)| intr.backproject((i % w) as f32, (i / w) as f32, *d))
        .collect()
}

/// Where the observed points came from.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub enum Source {
    /// A point-cloud file.
    Cloud,
    /// A depth image with these intrinsics.
    Depth(Intrinsics),
}

/// Reads the observation at `path`: a cloud file (PLY, NPY, NPZ, XYZ; NumPy arrays by
/// [`CLOUD_ARRAY_RULE`]), or a depth image, which needs `intrinsics` and may take a `mask`. The cloud is refused when empty or
/// when a coordinate is NaN or infinite.
pub fn read_observation(path: &Path, intrinsics: Option<PinholeParams>, mask: Option<&Path>) -> Result<(Vec<Vec3>, Source)> {
    if !path.is_file() {
        return Err(ReconError::input(path, "no such file"));
    }
    if is_depth_image(path)? {
        let Some(k) = intrinsics else {
            let why = if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("npy")) {
                format!(" (this .npy is read as a depth image by its shape: {CLOUD_ARRAY_RULE})")
            } else {
                String::new()
            };
            return Err(ReconError::input(
                path,
                format!("a depth image needs the camera intrinsics (--intrinsics fx,fy,cx,cy){why}"),
            ));
        };
        let (depth, w, h) = read_depth(path)?;
        let intr = Intrinsics { fx: k.fx, fy: k.fy, cx: k.cx, cy: k.cy, width: w, height: h };
        let m = mask.map(|m| read_mask(m, w, h)).transpose()?;
        let pts = depth_to_points(&depth, &intr, m.as_deref());
        if pts.is_empty() {
            return Err(ReconError::input(path, "the depth image has no valid pixel inside the mask"));
        }
        return Ok((pts, Source::Depth(intr)));
    }
    if mask.is_some() {
        return Err(ReconError::input(path, "--mask applies to depth images only"));
    }
    Ok((kinediff_data::cloud_io::read_point_cloud(path)?, Source::Cloud))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_pngs_and_npys_back_project_and_bad_input_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let (w, h) = (8u32, 6u32);
        let mut img = image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::new(w, h);
        img.put_pixel(4, 3, image::Luma([800]));
        img.put_pixel(1, 1, image::Luma([1000]));
        let png = dir.path().join("d.png");
        img.save(&png).unwrap();
        let k: PinholeParams = "10,10,4,3".parse().unwrap();
        let (pts, src) = read_observation(&png, Some(k), None).unwrap();
        assert_eq!(pts.len(), 2);
        assert!(matches!(src, Source::Depth(_)));
        assert!(pts.iter().any(|p| (*p - Vec3::new(0.0, 0.0, 0.8)).length() < 1e-6));
        assert!(pts.iter().any(|p| (*p - Vec3::new(-0.3, -0.2, 1.0)).length() < 1e-6));

        let mut mask = image::GrayImage::new(w, h);
        mask.put_pixel(4, 3, image::Luma([255]));
        let mpath = dir.path().join("m.png");
        mask.save(&mpath).unwrap();
        assert_eq!(read_observation(&png, Some(k), Some(&mpath)).unwrap().0.len(), 1);

        let npy = dir.path().join("d.npy");
        ndarray_npy::write_npy(&npy, &ndarray::Array2::<f32>::from_elem((30, 40), 0.5)).unwrap();
        assert_eq!(read_observation(&npy, Some(k), None).unwrap().0.len(), 1200);
        let e = read_observation(&npy, None, None).unwrap_err().to_string();
        assert!(e.contains("intrinsics") && e.contains("depth image by its shape"), "{e}");
        // A (3, N) cloud is a cloud, read without intrinsics (finding 2 of issue 25).
        let cols = ndarray::Array2::<f64>::from_shape_fn((3, 50), |(k, i)| if k == 2 { 1.0 } else { i as f64 * 1e-3 });
        ndarray_npy::write_npy(&npy, &cols).unwrap();
        let (pts, src) = read_observation(&npy, None, None).unwrap();
        assert_eq!((pts.len(), src), (50, Source::Cloud));
        assert_eq!(pts[7], Vec3::new(0.007, 0.007, 1.0));

        let err = |r: Result<(Vec<Vec3>, Source)>| r.unwrap_err().to_string();
        assert!(err(read_observation(&png, None, None)).contains("intrinsics"));
        assert!(err(read_observation(&dir.path().join("none.png"), Some(k), None)).contains("no such file"));
        let small = dir.path().join("s.png");
        image::GrayImage::new(3, 3).save(&small).unwrap();
        assert!(err(read_observation(&png, Some(k), Some(&small))).contains("mask is 3x3"));
        assert!(err(read_observation(&small, Some(k), None)).contains("16-bit"));
        let empty = dir.path().join("e.png");
        image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::new(4, 4).save(&empty).unwrap();
        assert!(err(read_observation(&empty, Some(k), None)).contains("no valid pixel"));
        let junk = dir.path().join("j.png");
        std::fs::write(&junk, b"not a png").unwrap();
        assert!(err(read_observation(&junk, Some(k), None)).contains("readable"));
        assert!("1,2,3".parse::<PinholeParams>().is_err());
        assert!("0,1,2,3".parse::<PinholeParams>().is_err());

        let cloud = dir.path().join("c.xyz");
        std::fs::write(&cloud, "0 0 1\n0 nan 1\n").unwrap();
        assert!(err(read_observation(&cloud, None, None)).contains("not finite"));
    }
}
