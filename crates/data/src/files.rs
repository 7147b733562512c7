//! File helpers: atomic writes, deterministic NPZ archives, 16-bit depth PNGs, JSON.

use crate::error::{DataError, Result};
use ndarray::{Array1, Array2, ArrayD};
use ndarray_npy::{NpzReader, NpzWriter, ReadableElement, WritableElement};
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Writes a file through a temporary sibling and a rename, so a crash never leaves half a file.
pub fn write_atomic(path: &Path, write: impl FnOnce(&mut BufWriter<File>) -> std::io::Result<()>) -> Result<()> {
    let tmp = tmp_path(path);
    let res = (|| {
        let mut w = BufWriter::new(File::create(&tmp)?);
        write(&mut w)?;
        w.flush()
    })();
    if let Err(e) = res.and_then(|_| std::fs::rename(&tmp, path)) {
        let _ = std::fs::remove_file(&tmp);
        return Err(DataError::io(path, e));
    }
    Ok(())
}

fn tmp_path(path: &Path) -> PathBuf {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    path.with_file_name(format!(".{name}.tmp{}", std::process::id()))
}

/// Writes a value as pretty JSON, atomically.
pub fn write_json(path: &Path, value: &impl Serialize) -> Result<()> {
    let text = serde_json::to_string_pretty(value).map_err(|e| DataError::format(path, e.to_string()))?;
    write_atomic(path, |w| w.write_all(text.as_bytes()))
}

/// Reads a JSON file into `T`, naming the file and the serde path at fault.
pub fn read_json<T: DeserializeOwned>(path: &Path) -> Result<T> {
    let text = std::fs::read_to_string(path).map_err(|e| DataError::io(path, e))?;
    serde_json::from_str(&text).map_err(|e| DataError::format(path, e.to_string()))
}

/// One named array of an NPZ archive.
pub enum NpzArray {
    /// 32-bit floats.
    F32(ArrayD<f32>),
    /// Bytes (labels).
    U8(ArrayD<u8>),
}

impl From<Array2<f32>> for NpzArray {
    fn from(a: Array2<f32>) -> Self {
        NpzArray::F32(a.into_dyn())
    }
}
impl From<Array1<f32>> for NpzArray {
    fn from(a: Array1<f32>) -> Self {
        NpzArray::F32(a.into_dyn())
    }
}
impl From<Array1<u8>> for NpzArray {
    fn from(a: Array1<u8>) -> Self {
        NpzArray::U8(a.into_dyn())
    }
}

/// Writes an uncompressed-deflate NPZ with fixed timestamps (byte-identical for equal inputs).
pub fn write_npz(path: &Path, arrays: Vec<(&str, NpzArray)>) -> Result<()> {
    let tmp = tmp_path(path);
    let res = (|| -> std::result::Result<(), String> {
        let file = File::create(&tmp).map_err(|e| e.to_string())?;
        let options: zip::write::SimpleFileOptions = zip::write::FileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .compression_level(Some(1))
            .last_modified_time(zip::DateTime::default());
        let mut npz = NpzWriter::new_with_options(BufWriter::new(file), options);
        for (name, arr) in &arrays {
            match arr {
                NpzArray::F32(a) => npz.add_array(*name, a),
                NpzArray::U8(a) => npz.add_array(*name, a),
            }
            .map_err(|e| e.to_string())?;
        }
        let w = npz.finish().map_err(|e| e.to_string())?;
        w.into_inner().map(|_| ()).map_err(|e| e.to_string())
    })();
    match res.and_then(|_| std::fs::rename(&tmp, path).map_err(|e| e.to_string())) {
        Ok(()) => Ok(()),
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            Err(DataError::format(path, format!("writing NPZ: {e}")))
        }
    }
}

/// Opens an NPZ archive for reading.
pub fn open_npz(path: &Path) -> Result<NpzReader<File>> {
    let f = File::open(path).map_err(|e| DataError::io(path, e))?;
    NpzReader::new(f).map_err(|e| DataError::format(path, format!("not an NPZ archive: {e}")))
}

/// Reads one array from an open archive, naming the file and array at fault.
pub fn npz_array<T: ReadableElement + WritableElement>(
    npz: &mut NpzReader<File>,
    path: &Path,
    name: &str,
) -> Result<ArrayD<T>> {
    npz.by_name(name).map_err(|e| DataError::format(path, format!("array '{name}': {e}")))
}

/// A part name usable as a file stem (anything but ASCII letters, digits, `-` and `_` becomes `_`).
pub fn file_stem(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect()
}

/// Writes depth (metres, 0 = none) as a 16-bit PNG in millimetres, the usual sensor format.
pub fn write_depth_png(path: &Path, depth: &[f32], width: u32, height: u32) -> Result<()> {
    let mm: Vec<u16> = depth.iter().map(|d| (d * 1000.0).round().clamp(0.0, u16::MAX as f32) as u16).collect();
    let img = image::ImageBuffer::<image::Luma<u16>, _>::from_raw(width, height, mm)
        .ok_or_else(|| DataError::Invalid(format!("depth buffer does not match {width}x{height}")))?;
    encode_png(path, &image::DynamicImage::ImageLuma16(img))
}

/// Reads a 16-bit millimetre depth PNG into metres.
pub fn read_depth_png(path: &Path) -> Result<(Vec<f32>, u32, u32)> {
    let img = image::open(path).map_err(|e| DataError::format(path, format!("unreadable PNG: {e}")))?;
    let img = match img {
        image::DynamicImage::ImageLuma16(i) => i,
        other => {
            return Err(DataError::format(
                path,
                format!("expected a 16-bit single-channel depth PNG, got {:?}", other.color()),
            ));
        }
    };
    let (w, h) = img.dimensions();
    Ok((img.into_raw().into_iter().map(depth_mm_to_m).collect(), w, h))
}

/// A 16-bit depth sample in millimetres as metres (0 stays 0: no measurement).
pub fn depth_mm_to_m(mm: u16) -> f32 {
    mm as f32 / 1000.0
}

/// Encodes any image as PNG, atomically.
pub fn encode_png(path: &Path, img: &image::DynamicImage) -> Result<()> {
    let mut bytes = Vec::new();
    img.write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
        .map_err(|e| DataError::format(path, e.to_string()))?;
    write_atomic(path, |w| w.write_all(&bytes))
}
