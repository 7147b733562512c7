//! Point clouds from files: PLY (ascii or binary), NPY and NPZ (float32 or float64; the NPZ
//! array `points`, or its only array) and plain text (XYZ: three numbers a line, separated by
//! spaces, tabs or commas; `#` starts a comment).
//!
//! A NumPy array is a cloud by [`CLOUD_ARRAY_RULE`]; a rank-2 `.npy` with both sides above
//! [`MAX_CLOUD_COLUMNS`] is a depth image instead (read by `kinediff reconstruct` with
//! `--intrinsics`).

use crate::error::{DataError, Result};
use crate::numpy::{NpyArray, Npz, read_npy};
use glam::Vec3;
use std::path::Path;

/// Most columns of an `(N, k)` cloud array (x, y, z and per-point extras: colour, normal, label).
pub const MAX_CLOUD_COLUMNS: usize = 16;

/// How a NumPy array is read: the rule stated in every refusal.
pub const CLOUD_ARRAY_RULE: &str = "a point-cloud array is (N, 3); (3, N) with N > 16; or (N, 4..16) with x, y, z in \
    its first three columns (leading axes of length 1 are dropped); a depth-image .npy is (H, W) metres with H and W above 16";

/// What a NumPy array holds, by its shape ([`CLOUD_ARRAY_RULE`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ArrayLayout {
    /// One point a row, x, y, z in the first three of `columns`.
    Rows {
        /// Values a row.
        columns: usize,
    },
    /// One point a column (`(3, N)`).
    Columns,
    /// A depth image `(H, W)`.
    DepthImage {
        /// Rows.
        height: usize,
        /// Columns.
        width: usize,
    },
    /// Neither; why.
    Neither(String),
}

/// The layout of an array of `shape`.
pub fn classify(shape: &[usize]) -> ArrayLayout {
    let mut s = shape;
    while s.len() > 2 && s[0] == 1 {
        s = &s[1..];
    }
    let [a, b] = s else {
        return ArrayLayout::Neither(format!("an array of rank {} is neither", s.len()));
    };
    let (a, b) = (*a, *b);
    match (a, b) {
        (_, 3) => ArrayLayout::Rows { columns: 3 },
        (3, n) if n > MAX_CLOUD_COLUMNS => ArrayLayout::Columns,
        (3, _) if b >= 4 => ArrayLayout::Neither(format!(
            "(3, {b}) is ambiguous (3 points of {b} values, or {b} points as columns): save it as (N, 3)"
        )),
        (_, k) if (4..=MAX_CLOUD_COLUMNS).contains(&k) => ArrayLayout::Rows { columns: k },
        (h, w) if h > MAX_CLOUD_COLUMNS && w > MAX_CLOUD_COLUMNS => ArrayLayout::DepthImage { height: h, width: w },
        _ => ArrayLayout::Neither(format!("({a}, {b}) is neither")),
    }
}

/// The points of a float array `a` read from `path` (`what` names it in messages).
pub fn cloud_from_array(a: &NpyArray, path: &Path, what: &str) -> Result<Vec<Vec3>> {
    a.require_float().map_err(|e| DataError::format(path, format!("{what} {e}")))?;
    let v = a.to_f32();
    match classify(&a.shape) {
        ArrayLayout::Rows { columns } => Ok(v.chunks_exact(columns).map(|r| Vec3::new(r[0], r[1], r[2])).collect()),
        ArrayLayout::Columns => {
            let n = v.len() / 3;
            Ok((0..n).map(|i| Vec3::new(v[i], v[n + i], v[2 * n + i])).collect())
        }
        ArrayLayout::DepthImage { .. } => Err(DataError::format(
            path,
            format!(
                "{what} of shape {:?} is a depth image, not a point cloud ({CLOUD_ARRAY_RULE}); \
                 `kinediff reconstruct` reads it with --intrinsics fx,fy,cx,cy",
                a.shape
            ),
        )),
        ArrayLayout::Neither(why) => Err(DataError::format(
            path,
            format!("{what} of shape {:?} is not a point cloud: {why} ({CLOUD_ARRAY_RULE})", a.shape),
        )),
    }
}

/// The array of an NPZ cloud: `points`, or the archive's only array.
pub fn npz_cloud_array(path: &Path) -> Result<(NpyArray, String)> {
    let mut npz = Npz::open(path)?;
    let names = npz.names();
    let name = if names.iter().any(|n| n == "points") {
        "points".to_string()
    } else if let [only] = &names[..] {
        only.clone()
    } else {
        return Err(DataError::format(
            path,
            format!("no array 'points' and {} arrays ({}): name the cloud 'points'", names.len(), names.join(", ")),
        ));
    };
    Ok((npz.array(&name)?, name))
}

/// Reads a point cloud, refusing empty clouds and non-finite values with the file and point at fault.
pub fn read_point_cloud(path: &Path) -> Result<Vec<Vec3>> {
    if !path.is_file() {
        return Err(DataError::io(path, std::io::Error::new(std::io::ErrorKind::NotFound, "no such file")));
    }
    let ext = path.extension().map(|e| e.to_string_lossy().to_lowercase()).unwrap_or_default();
    let pts = match ext.as_str() {
        "ply" => kinediff_geom::mesh_io::read_ply_points(path).map_err(|e| DataError::format(path, e.to_string()))?.0,
        "npy" => cloud_from_array(&read_npy(path)?, path, "the array")?,
        "npz" => {
            let (a, name) = npz_cloud_array(path)?;
            cloud_from_array(&a, path, &format!("array '{name}'"))?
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

fn read_text(path: &Path) -> Result<Vec<Vec3>> {
    let f = crate::numpy::open_regular(path)?;
    let mut text = String::new();
    std::io::Read::read_to_string(&mut std::io::BufReader::new(f), &mut text).map_err(|e| DataError::io(path, e))?;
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
        assert!(read_point_cloud(&wrong).unwrap_err().to_string().contains("not a point cloud"));
        assert!(read_point_cloud(&dir.path().join("missing.ply")).is_err());
    }

    /// Finding 2 of issue 25: NumPy's default float64 in an `.npz` was refused, and a `(3, N)`
    /// array was taken for a depth image.
    #[test]
    fn numpy_clouds_in_float64_npz_transposed_and_with_extra_columns_are_read() {
        let dir = tempfile::tempdir().unwrap();
        let pts: Vec<[f64; 3]> = (0..20).map(|i| [i as f64, 0.5, -(i as f64)]).collect();
        let rows = ndarray::Array2::from_shape_fn((20, 3), |(i, k)| pts[i][k]);
        let want: Vec<Vec3> = pts.iter().map(|p| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32)).collect();
        let npz = |name: &str, arrays: &[(&str, ndarray::Array2<f64>)]| {
            let p = dir.path().join(name);
            let mut w = ndarray_npy::NpzWriter::new(std::fs::File::create(&p).unwrap());
            for (n, a) in arrays {
                w.add_array(*n, a).unwrap();
            }
            w.finish().unwrap();
            p
        };
        // np.savez("cloud.npz", points=p) with float64, and np.savez("cloud.npz", p) (arr_0).
        assert_eq!(read_point_cloud(&npz("named.npz", &[("points", rows.clone())])).unwrap(), want);
        assert_eq!(read_point_cloud(&npz("only.npz", &[("arr_0", rows.clone())])).unwrap(), want);
        let two = npz("two.npz", &[("a", rows.clone()), ("b", rows.clone())]);
        assert!(read_point_cloud(&two).unwrap_err().to_string().contains("name the cloud 'points'"));
        // (3, N), and (N, 6) with colours after x, y, z.
        let t = dir.path().join("t.npy");
        ndarray_npy::write_npy(&t, &rows.t().to_owned()).unwrap();
        assert_eq!(read_point_cloud(&t).unwrap(), want);
        let wide = ndarray::Array2::from_shape_fn((20, 6), |(i, k)| if k < 3 { pts[i][k] } else { 0.7 });
        ndarray_npy::write_npy(&t, &wide).unwrap();
        assert_eq!(read_point_cloud(&t).unwrap(), want);
        ndarray_npy::write_npy(&t, &ndarray::Array3::<f32>::zeros((1, 20, 3))).unwrap();
        assert_eq!(read_point_cloud(&t).unwrap().len(), 20);
        // Ambiguous and depth-image shapes are refused, stating the rule.
        ndarray_npy::write_npy(&t, &ndarray::Array2::<f32>::zeros((3, 5))).unwrap();
        let e = read_point_cloud(&t).unwrap_err().to_string();
        assert!(e.contains("ambiguous") && e.contains("(N, 3)"), "{e}");
        ndarray_npy::write_npy(&t, &ndarray::Array2::<f32>::zeros((48, 64))).unwrap();
        let e = read_point_cloud(&t).unwrap_err().to_string();
        assert!(e.contains("depth image") && e.contains("--intrinsics"), "{e}");
        ndarray_npy::write_npy(&t, &ndarray::Array2::<i32>::zeros((5, 3))).unwrap();
        assert!(read_point_cloud(&t).unwrap_err().to_string().contains("float32 or float64 expected"));
    }
}
