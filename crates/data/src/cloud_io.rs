//! Point clouds from files: PLY (ascii or binary), NPY (`[N, 3]` float32/float64), NPZ (array
//! `points`, as the dataset's surface and view files) and plain text (XYZ: three numbers a line,
//! separated by spaces, tabs or commas; `#` starts a comment).

use crate::error::{DataError, Result};
use glam::Vec3;
use ndarray::ArrayD;
use ndarray_npy::ReadNpyExt;
use std::path::Path;

/// Reads a point cloud, refusing empty clouds and non-finite values with the file and point at fault.
pub fn read_point_cloud(path: &Path) -> Result<Vec<Vec3>> {
    if !path.is_file() {
        return Err(DataError::io(path, std::io::Error::new(std::io::ErrorKind::NotFound, "no such file")));
    }
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase()).unwrap_or_default();
    let pts = match ext.as_str() {
        "ply" => kinediff_geom::mesh_io::read_ply_points(path).map_err(|e| DataError::format(path, e.to_string()))?.0,
        "npy" => {
            let f = std::fs::File::open(path).map_err(|e| DataError::io(path, e))?;
            let a = match ArrayD::<f32>::read_npy(f) {
                Ok(a) => a,
                Err(_) => {
                    let f = std::fs::File::open(path).map_err(|e| DataError::io(path, e))?;
                    ArrayD::<f64>::read_npy(f)
                        .map_err(|e| DataError::format(path, format!("not a float32/float64 NPY array: {e}")))?
                        .mapv(|v| v as f32)
                }
            };
            rows(a, path, "the array")?
        }
        "npz" => {
            let mut npz = crate::files::open_npz(path)?;
            rows(crate::files::npz_array::<f32>(&mut npz, path, "points")?, path, "array 'points'")?
        }
        "xyz" | "txt" | "pts" | "csv" => read_text(path)?,
        _ => {
            return Err(DataError::format(
                path,
                format!("unknown point-cloud extension '.{ext}' (use .ply, .npy, .npz, .xyz, .txt, .pts or .csv)"),
            ));
        }
    };
    check_cloud(&pts, path)?;
    Ok(pts)
}

/// Refuses an empty cloud or one with a NaN or infinite coordinate.
pub fn check_cloud(pts: &[Vec3], path: &Path) -> Result<()> {
    if pts.is_empty() {
        return Err(DataError::format(path, "the point cloud is empty"));
    }
    if let Some(i) = pts.iter().position(|p| !p.is_finite()) {
        return Err(DataError::format(path, format!("point {i} is not finite ({})", pts[i])));
    }
    Ok(())
}

fn rows(a: ArrayD<f32>, path: &Path, what: &str) -> Result<Vec<Vec3>> {
    if a.ndim() != 2 || a.shape()[1] != 3 {
        return Err(DataError::format(path, format!("{what} has shape {:?}, expected [N, 3]", a.shape())));
    }
    let v: Vec<f32> = a.iter().copied().collect();
    Ok(v.chunks_exact(3).map(Vec3::from_slice).collect())
}

fn read_text(path: &Path) -> Result<Vec<Vec3>> {
    let text = std::fs::read_to_string(path).map_err(|e| DataError::io(path, e))?;
    let mut pts = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let vals: Vec<&str> = line.split(|c: char| c.is_whitespace() || c == ',').filter(|s| !s.is_empty()).collect();
        let parsed: Option<Vec<f32>> = vals.iter().take(3).map(|s| s.parse().ok()).collect();
        match parsed {
            Some(v) if v.len() == 3 => pts.push(Vec3::new(v[0], v[1], v[2])),
            _ => {
                return Err(DataError::format(path, format!("line {}: expected three numbers, found '{line}'", n + 1)));
            }
        }
    }
    Ok(pts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_npy_and_ply_clouds_read_back_and_bad_ones_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let xyz = dir.path().join("a.xyz");
        std::fs::write(&xyz, "# header\n0 0 0\n1.5, 2, 3\n\n-1\t0 4 0.2 0.3\n").unwrap();
        let p = read_point_cloud(&xyz).unwrap();
        assert_eq!(p, vec![Vec3::ZERO, Vec3::new(1.5, 2.0, 3.0), Vec3::new(-1.0, 0.0, 4.0)]);

        let npy = dir.path().join("a.npy");
        ndarray_npy::write_npy(&npy, &ndarray::arr2(&[[1.0f64, 2.0, 3.0], [4.0, 5.0, 6.0]])).unwrap();
        assert_eq!(read_point_cloud(&npy).unwrap()[1], Vec3::new(4.0, 5.0, 6.0));

        let ply = dir.path().join("a.ply");
        kinediff_geom::mesh_io::write_point_cloud_ply(&ply, &p, None, None).unwrap();
        assert_eq!(read_point_cloud(&ply).unwrap(), p);

        let bad = |name: &str, body: &str| {
            let f = dir.path().join(name);
            std::fs::write(&f, body).unwrap();
            read_point_cloud(&f).unwrap_err().to_string()
        };
        assert!(bad("e.xyz", "# nothing\n").contains("empty"));
        assert!(bad("n.xyz", "0 0 nan\n").contains("not finite"));
        assert!(bad("t.xyz", "0 0\n").contains("line 1"));
        assert!(bad("u.obj", "v 0 0 0\n").contains("unknown point-cloud extension"));
        let wrong = dir.path().join("w.npy");
        ndarray_npy::write_npy(&wrong, &ndarray::arr2(&[[1.0f32, 2.0]])).unwrap();
        assert!(read_point_cloud(&wrong).unwrap_err().to_string().contains("expected [N, 3]"));
        assert!(read_point_cloud(&dir.path().join("missing.ply")).is_err());
    }
}
