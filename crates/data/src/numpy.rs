//! NumPy files (`.npy`, `.npz`) read with every size checked against the file before anything
//! is allocated: the header's length against the bytes there are, the shape's element count
//! times the dtype's size against the data that follows, and an archive entry's declared size
//! against its compressed size and the archive's. Float (`f4`, `f8`), integer, unsigned and bool
//! dtypes of either byte order, C or Fortran order.
//!
//! Written by hand rather than through ndarray-npy's reader, which allocates the header length
//! and the shape's bytes it reads before checking them against the file (a 100-byte file could
//! ask for a terabyte) and parses the header recursively.

use crate::error::{DataError, Result};
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::{Path, PathBuf};

/// Longest header accepted (NumPy's own `max_header_size` default is 10 000).
pub const MAX_HEADER_LEN: usize = 65_536;
/// Deflate cannot expand data more than about 1032 times; an entry claiming more lies.
const MAX_DEFLATE_RATIO: u64 = 1032;

/// An element type of an array.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dtype {
    /// `f` (float), `i` (signed), `u` (unsigned) or `b` (bool).
    pub kind: char,
    /// Bytes per element.
    pub size: usize,
    /// Big-endian data.
    pub big_endian: bool,
}

impl std::fmt::Display for Dtype {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let order = if self.size == 1 { '|' } else if self.big_endian { '>' } else { '<' };
        write!(f, "{order}{}{}", self.kind, self.size)
    }
}

impl Dtype {
    /// Parses a NumPy type descriptor such as `<f4`, `>f8`, `|u1`, `|b1`.
    pub fn parse(descr: &str) -> std::result::Result<Self, String> {
        let unsupported = || format!("dtype '{descr}' is not supported (floats, integers and bools only)");
        let mut chars = descr.chars();
        let (big_endian, rest) = match chars.next() {
            Some('<') | Some('|') | Some('=') => (false, chars.as_str()),
            Some('>') => (true, chars.as_str()),
            _ => return Err(unsupported()),
        };
        let mut rest = rest.chars();
        let kind = rest.next().ok_or_else(unsupported)?;
        let size: usize = rest.as_str().parse().map_err(|_| unsupported())?;
        let ok = match kind {
            'f' => matches!(size, 4 | 8),
            'i' | 'u' => matches!(size, 1 | 2 | 4 | 8),
            'b' => size == 1,
            _ => false,
        };
        if !ok {
            return Err(unsupported());
        }
        Ok(Self { kind, size, big_endian })
    }

    /// Element `i` of `bytes` as a float.
    fn get(&self, bytes: &[u8], i: usize) -> f64 {
        let b = &bytes[i * self.size..(i + 1) * self.size];
        macro_rules! num {
            ($t:ty) => {{
                let a = b.try_into().unwrap_or_default();
                (if self.big_endian { <$t>::from_be_bytes(a) } else { <$t>::from_le_bytes(a) }) as f64
            }};
        }
        match (self.kind, self.size) {
            ('f', 4) => num!(f32),
            ('f', 8) => num!(f64),
            ('i', 1) => b[0] as i8 as f64,
            ('i', 2) => num!(i16),
            ('i', 4) => num!(i32),
            ('i', 8) => num!(i64),
            ('u', 2) => num!(u16),
            ('u', 4) => num!(u32),
            ('u', 8) => num!(u64),
            _ => b[0] as f64,
        }
    }
}

/// An array read from a `.npy` file or an `.npz` entry, its data in C order.
#[derive(Clone, Debug, PartialEq)]
pub struct NpyArray {
    /// Shape (empty for a scalar).
    pub shape: Vec<usize>,
    /// Element type.
    pub dtype: Dtype,
    /// Raw element bytes, C order.
    bytes: Vec<u8>,
}

impl NpyArray {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.bytes.len() / self.dtype.size
    }

    /// True for an array without elements.
    pub fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    /// The values as `f32` (floats of either size; integers converted).
    pub fn to_f32(&self) -> Vec<f32> {
        if self.dtype == (Dtype { kind: 'f', size: 4, big_endian: false }) {
            return self.bytes.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
        }
        (0..self.len()).map(|i| self.dtype.get(&self.bytes, i) as f32).collect()
    }

    /// The values as `f64`.
    pub fn to_f64(&self) -> Vec<f64> {
        (0..self.len()).map(|i| self.dtype.get(&self.bytes, i)).collect()
    }

    /// The values as bytes, refusing a float or a value outside `0..=255`.
    pub fn to_u8(&self) -> std::result::Result<Vec<u8>, String> {
        if self.dtype.kind == 'f' {
            return Err(format!("holds {} floats where bytes (labels) are expected", self.dtype));
        }
        (0..self.len())
            .map(|i| {
                let v = self.dtype.get(&self.bytes, i);
                if (0.0..=255.0).contains(&v) { Ok(v as u8) } else { Err(format!("element {i} ({v}) is not a byte")) }
            })
            .collect()
    }

    /// Requires a float dtype (what point clouds and depth images are).
    pub fn require_float(&self) -> std::result::Result<(), String> {
        if self.dtype.kind == 'f' {
            Ok(())
        } else {
            Err(format!("holds {} values; float32 or float64 expected", self.dtype))
        }
    }
}

/// A parsed `.npy` header.
#[derive(Clone, Debug, PartialEq)]
pub struct NpyHeader {
    /// Element type.
    pub dtype: Dtype,
    /// Column-major data.
    pub fortran_order: bool,
    /// Shape.
    pub shape: Vec<usize>,
    /// Offset of the data from the start of the file.
    pub data_offset: usize,
}

impl NpyHeader {
    /// Bytes of data the header's shape and dtype need (`None` on overflow).
    pub fn data_len(&self) -> Option<usize> {
        self.shape.iter().try_fold(self.dtype.size, |acc, &d| acc.checked_mul(d))
    }
}

/// Reads and checks the header of a `.npy` stream of `total` bytes.
pub fn read_header(r: &mut impl Read, total: u64) -> std::result::Result<NpyHeader, String> {
    let mut pre = [0u8; 8];
    r.read_exact(&mut pre).map_err(|_| format!("{total} bytes: too short for an NPY file"))?;
    if &pre[..6] != b"\x93NUMPY" {
        return Err("not an NPY file (no \\x93NUMPY magic)".into());
    }
    let (len_bytes, version) = match pre[6] {
        1 => (2, 1),
        2 | 3 => (4, pre[6]),
        v => return Err(format!("NPY format version {v}.{} is not supported", pre[7])),
    };
    let mut lb = [0u8; 4];
    r.read_exact(&mut lb[..len_bytes]).map_err(|_| "truncated NPY header".to_string())?;
    let header_len = u32::from_le_bytes(lb) as usize;
    let data_offset = 8 + len_bytes + header_len;
    if header_len > MAX_HEADER_LEN {
        return Err(format!("the NPY header claims {header_len} bytes, over the {MAX_HEADER_LEN} accepted"));
    }
    if data_offset as u64 > total {
        return Err(format!("the NPY header claims {header_len} bytes but the file has {total} in all"));
    }
    let mut text = vec![0u8; header_len];
    r.read_exact(&mut text).map_err(|_| "truncated NPY header".to_string())?;
    let text = match version {
        3 => String::from_utf8(text).map_err(|_| "the NPY header is not UTF-8".to_string())?,
        _ if text.is_ascii() => String::from_utf8(text).unwrap_or_default(),
        _ => return Err("the NPY header is not ASCII".into()),
    };
    let (descr, fortran_order, shape) = parse_dict(&text)?;
    let dtype = Dtype::parse(&descr)?;
    Ok(NpyHeader { dtype, fortran_order, shape, data_offset })
}

/// The header dictionary `{'descr': '<f4', 'fortran_order': False, 'shape': (3, 4), }`, parsed
/// without recursion (a nested value is refused).
fn parse_dict(text: &str) -> std::result::Result<(String, bool, Vec<usize>), String> {
    let bad = |what: &str| format!("malformed NPY header ({what}): {}", text.chars().take(120).collect::<String>());
    let s = text.trim_end_matches(['\n', ' ', '\0']).trim();
    let s = s.strip_prefix('{').and_then(|s| s.strip_suffix('}')).ok_or_else(|| bad("not a dictionary"))?;
    let (mut descr, mut fortran, mut shape) = (None, None, None);
    let mut rest = s.trim_start();
    while !rest.is_empty() {
        let (key, after) = string_literal(rest).ok_or_else(|| bad("a key is not a string"))?;
        let after = after.trim_start().strip_prefix(':').ok_or_else(|| bad("no ':' after a key"))?.trim_start();
        rest = match key.as_str() {
            "descr" => {
                let (v, a) = string_literal(after).ok_or_else(|| bad("'descr' is not a simple dtype string"))?;
                descr = Some(v);
                a
            }
            "fortran_order" => {
                let (v, a) = if let Some(a) = after.strip_prefix("True") {
                    (true, a)
                } else if let Some(a) = after.strip_prefix("False") {
                    (false, a)
                } else {
                    return Err(bad("'fortran_order' is not True or False"));
                };
                fortran = Some(v);
                a
            }
            "shape" => {
                let inner = after.strip_prefix('(').ok_or_else(|| bad("'shape' is not a tuple"))?;
                let end = inner.find(')').ok_or_else(|| bad("'shape' is not closed"))?;
                let dims = inner[..end]
                    .split(',')
                    .map(str::trim)
                    .filter(|d| !d.is_empty())
                    .map(|d| d.trim_end_matches('L').parse::<usize>().map_err(|_| bad("'shape' holds a non-integer")))
                    .collect::<std::result::Result<Vec<_>, _>>()?;
                shape = Some(dims);
                &inner[end + 1..]
            }
            other => return Err(bad(&format!("unknown key '{other}'"))),
        };
        rest = rest.trim_start();
        rest = rest.strip_prefix(',').unwrap_or(rest).trim_start();
    }
    match (descr, fortran, shape) {
        (Some(d), Some(f), Some(s)) => Ok((d, f, s)),
        _ => Err(bad("'descr', 'fortran_order' or 'shape' missing")),
    }
}

/// A Python string literal at the start of `s` (no escapes) and what follows it.
fn string_literal(s: &str) -> Option<(String, &str)> {
    let q = s.chars().next().filter(|c| *c == '\'' || *c == '"')?;
    let end = s[1..].find(q)? + 1;
    Some((s[1..end].to_string(), &s[end + 1..]))
}

/// Reads the data of `header` from `r`, which holds `available` bytes after the header;
/// `exact_capacity` allocates the checked size at once (a file), else the buffer grows as the
/// data arrives (a compressed stream whose declared size may lie).
fn read_data(r: &mut impl Read, header: NpyHeader, available: u64, exact_capacity: bool) -> std::result::Result<NpyArray, String> {
    let need = header.data_len().ok_or_else(|| format!("the shape {:?} overflows", header.shape))?;
    if need as u64 != available {
        return Err(format!(
            "the header's shape {:?} of {} needs {need} bytes of data but {available} follow the header",
            header.shape, header.dtype
        ));
    }
    let mut bytes = Vec::with_capacity(if exact_capacity { need } else { need.min(1 << 24) });
    r.take(need as u64).read_to_end(&mut bytes).map_err(|e| format!("reading the data: {e}"))?;
    if bytes.len() != need {
        return Err(format!("the data ends after {} of its {need} bytes", bytes.len()));
    }
    if header.fortran_order && header.shape.len() > 1 {
        bytes = fortran_to_c(&bytes, &header.shape, header.dtype.size);
    }
    Ok(NpyArray { shape: header.shape, dtype: header.dtype, bytes })
}

/// Reorders column-major element bytes into row-major.
fn fortran_to_c(bytes: &[u8], shape: &[usize], size: usize) -> Vec<u8> {
    let n = bytes.len() / size;
    // Strides of the column-major layout.
    let mut fstride = vec![1usize; shape.len()];
    for k in 1..shape.len() {
        fstride[k] = fstride[k - 1] * shape[k - 1];
    }
    let mut out = Vec::with_capacity(bytes.len());
    let mut idx = vec![0usize; shape.len()];
    for _ in 0..n {
        let src: usize = idx.iter().zip(&fstride).map(|(i, s)| i * s).sum();
        out.extend_from_slice(&bytes[src * size..(src + 1) * size]);
        for k in (0..shape.len()).rev() {
            idx[k] += 1;
            if idx[k] < shape[k] {
                break;
            }
            idx[k] = 0;
        }
    }
    out
}

/// Reads a `.npy` file, refusing a header that does not match the file's size.
pub fn read_npy(path: &Path) -> Result<NpyArray> {
    let f = open_regular(path)?;
    let total = f.metadata().map_err(|e| DataError::io(path, e))?.len();
    let mut r = BufReader::new(f);
    let header = read_header(&mut r, total).map_err(|e| DataError::format(path, e))?;
    let available = total - header.data_offset as u64;
    read_data(&mut r, header, available, true).map_err(|e| DataError::format(path, e))
}

/// The bytes of an NPY 1.0 file with this header, written as given and unchecked (`shape` is a
/// Python tuple such as `(2, 3)`), then `data`: for tests of hostile headers.
pub fn npy_file_bytes(descr: &str, fortran: bool, shape: &str, data: &[u8]) -> Vec<u8> {
    let mut h = format!("{{'descr': '{descr}', 'fortran_order': {}, 'shape': {shape}, }}", if fortran { "True" } else { "False" });
    // The header ends in a newline, padded so that the data starts on a 64-byte boundary.
    while (10 + h.len() + 1) % 64 != 0 {
        h.push(' ');
    }
    h.push('\n');
    let mut b = b"\x93NUMPY\x01\x00".to_vec();
    b.extend_from_slice(&(h.len() as u16).to_le_bytes());
    b.extend_from_slice(h.as_bytes());
    b.extend_from_slice(data);
    b
}

/// Opens a regular file (not a folder, a device or a pipe, which could be endless).
pub fn open_regular(path: &Path) -> Result<File> {
    let meta = std::fs::metadata(path).map_err(|e| DataError::io(path, e))?;
    if !meta.is_file() {
        return Err(DataError::format(path, "not a regular file"));
    }
    File::open(path).map_err(|e| DataError::io(path, e))
}

/// An open `.npz` archive.
pub struct Npz {
    path: PathBuf,
    size: u64,
    zip: zip::ZipArchive<BufReader<File>>,
}

impl Npz {
    /// Opens an archive.
    pub fn open(path: &Path) -> Result<Self> {
        let f = open_regular(path)?;
        let size = f.metadata().map_err(|e| DataError::io(path, e))?.len();
        let zip = zip::ZipArchive::new(BufReader::new(f))
            .map_err(|e| DataError::format(path, format!("not an NPZ (zip) archive: {e}")))?;
        Ok(Self { path: path.to_path_buf(), size, zip })
    }

    /// The arrays' names (`.npy` suffixes stripped, as NumPy does).
    pub fn names(&self) -> Vec<String> {
        self.zip.file_names().map(|n| n.strip_suffix(".npy").unwrap_or(n).to_string()).collect()
    }

    /// Reads the array `name` (entry `name` or `name.npy`).
    pub fn array(&mut self, name: &str) -> Result<NpyArray> {
        let entry = [format!("{name}.npy"), name.to_string()].into_iter().find(|e| self.zip.index_for_name(e).is_some());
        let Some(entry) = entry else {
            return Err(DataError::format(
                &self.path,
                format!("no array '{name}' (the archive holds {})", self.names().join(", ")),
            ));
        };
        let (path, archive) = (self.path.clone(), self.size);
        let fail = |e: String| DataError::format(&path, format!("array '{name}': {e}"));
        let mut file = self.zip.by_name(&entry).map_err(|e| fail(e.to_string()))?;
        let (size, packed) = (file.size(), file.compressed_size());
        if packed > archive {
            return Err(fail(format!("the entry claims {packed} compressed bytes in a {archive}-byte archive")));
        }
        let most = match file.compression() {
            zip::CompressionMethod::Stored => packed,
            _ => packed.saturating_mul(MAX_DEFLATE_RATIO).saturating_add(1024),
        };
        if size > most {
            return Err(fail(format!("the entry claims {size} bytes from {packed} compressed ones, more than it can hold")));
        }
        let header = read_header(&mut file, size).map_err(fail)?;
        let available = size - header.data_offset as u64;
        read_data(&mut file, header, available, false).map_err(fail)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_what_ndarray_npy_writes_in_every_float_size_and_order() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.npy");
        let a = ndarray::arr2(&[[1.0f64, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        ndarray_npy::write_npy(&p, &a).unwrap();
        let r = read_npy(&p).unwrap();
        assert_eq!((r.shape.clone(), r.dtype.to_string()), (vec![2, 3], "<f8".to_string()));
        assert_eq!(r.to_f32(), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        // Fortran order and big-endian float32.
        let data: Vec<u8> = [1.0f32, 4.0, 2.0, 5.0, 3.0, 6.0].iter().flat_map(|v| v.to_be_bytes()).collect();
        std::fs::write(&p, npy_file_bytes(">f4", true, "(2, 3)", &data)).unwrap();
        assert_eq!(read_npy(&p).unwrap().to_f32(), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let labels = npy_file_bytes("|u1", false, "(3,)", &[0, 1, 255]);
        std::fs::write(&p, labels).unwrap();
        assert_eq!(read_npy(&p).unwrap().to_u8().unwrap(), vec![0, 1, 255]);
    }

    /// Finding 3 of issue 25: a 100-byte file claiming shape (100000000000, 3) aborted the
    /// process allocating 1.2 TB; it is refused from its size, naming the file.
    #[test]
    fn a_header_claiming_more_data_than_the_file_holds_is_refused_before_allocating() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("huge.npy");
        std::fs::write(&p, npy_file_bytes("<f4", false, "(100000000000, 3)", &[0; 24])).unwrap();
        let e = read_npy(&p).unwrap_err().to_string();
        assert!(e.contains("huge.npy") && e.contains("1200000000000 bytes"), "{e}");
        std::fs::write(&p, npy_file_bytes("<f8", false, "(99999999999999999999, 3)", &[])).unwrap();
        assert!(read_npy(&p).unwrap_err().to_string().contains("non-integer"));
        std::fs::write(&p, npy_file_bytes("<f8", false, "(4611686018427387904, 4)", &[])).unwrap();
        assert!(read_npy(&p).unwrap_err().to_string().contains("overflows"));
        let mut b = b"\x93NUMPY\x02\x00".to_vec();
        b.extend_from_slice(&u32::MAX.to_le_bytes());
        std::fs::write(&p, b).unwrap();
        assert!(read_npy(&p).unwrap_err().to_string().contains("header claims"));
        for (descr, shape, want) in [("<c8", "(1,)", "not supported"), ("<f4", "((1,),)", "non-integer"), ("<f4", "(2,)", "needs 8 bytes")] {
            std::fs::write(&p, npy_file_bytes(descr, false, shape, &[0; 4])).unwrap();
            let e = read_npy(&p).unwrap_err().to_string();
            assert!(e.contains(want), "{descr} {shape}: {e}");
        }
    }

    #[test]
    fn npz_entries_are_checked_against_the_archive() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.npz");
        let mut w = ndarray_npy::NpzWriter::new_with_options(File::create(&p).unwrap(), zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated));
        w.add_array("points", &ndarray::Array2::<f64>::zeros((5, 3))).unwrap();
        w.finish().unwrap();
        let mut z = Npz::open(&p).unwrap();
        assert_eq!(z.names(), vec!["points"]);
        assert_eq!(z.array("points").unwrap().shape, vec![5, 3]);
        assert!(z.array("normals").unwrap_err().to_string().contains("no array 'normals'"));
        // An entry whose header claims a huge shape.
        let mut w = zip::ZipWriter::new(File::create(&p).unwrap());
        w.start_file("points.npy", zip::write::SimpleFileOptions::default()).unwrap();
        std::io::Write::write_all(&mut w, &npy_file_bytes("<f4", false, "(100000000000, 3)", &[0; 12])).unwrap();
        w.finish().unwrap();
        let e = Npz::open(&p).unwrap().array("points").unwrap_err().to_string();
        assert!(e.contains("a.npz") && e.contains("'points'") && e.contains("needs"), "{e}");
    }
}
