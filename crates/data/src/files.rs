//! File helpers: atomic writes, deterministic NPZ archives, 16-bit depth PNGs, JSON.

use crate::error::{DataError, Result};
use ndarray::{Array1, Array2, ArrayD};
use crate::numpy::{NpyArray, Npz};
use ndarray_npy::NpzWriter;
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

/// Opens an NPZ archive for reading (sizes checked against the file: [`crate::numpy`]).
pub fn open_npz(path: &Path) -> Result<Npz> {
    Npz::open(path)
}

/// An element type an NPZ array can be read as.
pub trait NpzElement: Sized {
    /// The array's values as `Self`, or why they cannot be.
    fn values(a: &NpyArray) -> std::result::Result<Vec<Self>, String>;
}

impl NpzElement for f32 {
    fn values(a: &NpyArray) -> std::result::Result<Vec<Self>, String> {
        a.require_float()?;
        Ok(a.to_f32())
    }
}

impl NpzElement for u8 {
    fn values(a: &NpyArray) -> std::result::Result<Vec<Self>, String> {
        a.to_u8()
    }
}

/// Reads one array from an open archive, naming the file and array at fault.
pub fn npz_array<T: NpzElement>(npz: &mut Npz, path: &Path, name: &str) -> Result<ArrayD<T>> {
    let a = npz.array(name)?;
    let v = T::values(&a).map_err(|e| DataError::format(path, format!("array '{name}' {e}")))?;
    ArrayD::from_shape_vec(ndarray::IxDyn(&a.shape), v).map_err(|e| DataError::format(path, format!("array '{name}': {e}")))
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

/// Decodes a PNG after checking the dimensions in its header against the file's size: a
/// deflated image cannot hold more than about 1032 raw bytes per stored byte, so a small file
/// claiming a huge image is refused before its pixels are allocated.
pub fn open_png(path: &Path) -> Result<image::DynamicImage> {
    let f = crate::numpy::open_regular(path)?;
    let size = f.metadata().map_err(|e| DataError::io(path, e))?.len();
    let reader = png::Decoder::new(std::io::BufReader::new(f))
        .read_info()
        .map_err(|e| DataError::format(path, format!("unreadable PNG: {e}")))?;
    let info = reader.info();
    let raw = info.raw_row_length() as u64 * info.height as u64;
    if raw > size.saturating_mul(1032).saturating_add(1 << 16) {
        return Err(DataError::format(
            path,
            format!("the PNG header claims {}x{} pixels, more than its {size} bytes can hold", info.width, info.height),
        ));
    }
    drop(reader);
    let mut r = image::ImageReader::open(path).map_err(|e| DataError::io(path, e))?;
    r.set_format(image::ImageFormat::Png);
    r.decode().map_err(|e| DataError::format(path, format!("unreadable PNG: {e}")))
}

/// Reads a 16-bit millimetre depth PNG into metres.
pub fn read_depth_png(path: &Path) -> Result<(Vec<f32>, u32, u32)> {
    let img = open_png(path)?;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// CRC-32 of PNG chunks (bitwise: a test needs no table).
    fn crc32(bytes: &[u8]) -> u32 {
        let mut c = !0u32;
        for &b in bytes {
            c ^= u32::from(b);
            for _ in 0..8 {
                c = if c & 1 == 1 { 0xEDB8_8320 ^ (c >> 1) } else { c >> 1 };
            }
        }
        !c
    }

    #[test]
    fn a_small_png_claiming_a_huge_image_is_refused_before_decoding() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("depth.png");
        write_depth_png(&p, &[0.5; 4], 2, 2).unwrap();
        assert_eq!(read_depth_png(&p).unwrap(), (vec![0.5; 4], 2, 2));
        // IHDR follows the 8-byte signature: length, "IHDR", width, height, ..., CRC.
        let mut b = std::fs::read(&p).unwrap();
        b[16..20].copy_from_slice(&60_000u32.to_be_bytes());
        b[20..24].copy_from_slice(&60_000u32.to_be_bytes());
        let crc = crc32(&b[12..29]);
        b[29..33].copy_from_slice(&crc.to_be_bytes());
        std::fs::write(&p, &b).unwrap();
        let e = read_depth_png(&p).unwrap_err().to_string();
        assert!(e.contains("depth.png") && e.contains("claims 60000x60000 pixels"), "{e}");
    }
}
