//! [`NpzReader`]: the `.npy` arrays of a trial archive, read back and checked against
//! [`super::ARRAYS`] (dtype, rank and fixed dimensions), the counterpart of [`super::npz`].
//!
//! Only what the writer produces is accepted: `.npy` version 1.0, C order, little-endian
//! `float64`, `uint64`, `int64` or `uint8`. Anything else is a [`LogError::Malformed`].

use super::{ARRAYS, ArraySpec, LogError};
use std::io::{Read, Seek};
use std::path::{Path, PathBuf};
use zip::ZipArchive;

/// An element type the reader decodes.
pub(crate) trait NpyRead: Sized {
    /// numpy's descriptor of it (`'<f8'`, ...).
    const DESCR: &'static str;
    /// The dtype name [`ARRAYS`] gives it.
    const DTYPE: &'static str;
    /// Bytes per element.
    const SIZE: usize;
    /// Decodes one element from exactly [`Self::SIZE`] little-endian bytes.
    fn from_le(bytes: &[u8]) -> Self;
}

/// `NpyRead` for number types, decoded with `from_le_bytes`.
macro_rules! le_read {
    ($($t:ty => $descr:literal, $dtype:literal),*) => {$(
        impl NpyRead for $t {
            const DESCR: &'static str = $descr;
            const DTYPE: &'static str = $dtype;
            const SIZE: usize = size_of::<$t>();
            fn from_le(bytes: &[u8]) -> Self {
                let mut b = [0u8; size_of::<$t>()];
                b.copy_from_slice(bytes);
                <$t>::from_le_bytes(b)
            }
        }
    )*};
}

le_read!(f64 => "<f8", "float64", u64 => "<u8", "uint64", i64 => "<i8", "int64", u8 => "|u1", "uint8");

/// One decoded array: its shape and its elements in C order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Array<T> {
    /// The dimensions.
    pub shape: Vec<usize>,
    /// `shape.iter().product()` elements.
    pub data: Vec<T>,
}

/// A trial archive open for reading.
pub(crate) struct NpzReader<R: Read + Seek> {
    zip: ZipArchive<R>,
    path: PathBuf,
}

impl NpzReader<std::fs::File> {
    /// Opens the archive at `path`.
    ///
    /// # Errors
    /// [`LogError::Io`] if it cannot be opened, [`LogError::Malformed`] if it is not a zip archive.
    pub(crate) fn open(path: &Path) -> Result<Self, LogError> {
        let file = std::fs::File::open(path).map_err(|source| LogError::Io {
            path: path.to_owned(),
            source,
        })?;
        Self::new(file, path)
    }
}

impl<R: Read + Seek> NpzReader<R> {
    /// Reads the archive in `inner`; `path` names it in errors.
    ///
    /// # Errors
    /// [`LogError::Malformed`] if it is not a zip archive.
    pub(crate) fn new(inner: R, path: &Path) -> Result<Self, LogError> {
        let zip = ZipArchive::new(inner).map_err(|e| LogError::Malformed {
            path: path.to_owned(),
            message: format!("not a numpy archive: {e}"),
        })?;
        Ok(Self {
            zip,
            path: path.to_owned(),
        })
    }

    fn malformed(&self, message: String) -> LogError {
        LogError::Malformed {
            path: self.path.clone(),
            message,
        }
    }

    /// True if the archive holds array `name`.
    pub(crate) fn has(&self, name: &str) -> bool {
        self.zip.index_for_name(&format!("{name}.npy")).is_some()
    }

    /// Array `name`, which must be described in [`ARRAYS`] with element type `T`, and whose
    /// header must match its description.
    ///
    /// # Errors
    /// [`LogError::Malformed`] if the member is missing or its header or size disagree.
    pub(crate) fn read<T: NpyRead>(&mut self, name: &str) -> Result<Array<T>, LogError> {
        let Some(spec) = ARRAYS.iter().find(|a| a.name == name) else {
            return Err(self.malformed(format!("`{name}` is not an array of the format")));
        };
        if spec.dtype != T::DTYPE {
            return Err(self.malformed(format!(
                "`{name}` is {}, read as {}",
                spec.dtype,
                T::DTYPE
            )));
        }
        let mut bytes = Vec::new();
        let read = match self.zip.by_name(&format!("{name}.npy")) {
            Ok(mut member) => member.read_to_end(&mut bytes).map_err(|e| e.to_string()),
            Err(e) => Err(format!("no array `{name}` ({e})")),
        };
        read.map_err(|m| self.malformed(m))?;
        decode::<T>(spec, &bytes).map_err(|m| self.malformed(format!("array `{name}`: {m}")))
    }
}

/// Decodes one `.npy` member described by `spec`.
fn decode<T: NpyRead>(spec: &ArraySpec, bytes: &[u8]) -> Result<Array<T>, String> {
    let Some((magic, rest)) = bytes.split_at_checked(8) else {
        return Err("shorter than a .npy header".into());
    };
    if &magic[..6] != b"\x93NUMPY" {
        return Err("not a .npy array (bad magic)".into());
    }
    if magic[6..] != [1, 0] {
        return Err(format!(
            ".npy version {}.{}; only 1.0 is read",
            magic[6], magic[7]
        ));
    }
    let Some((len, rest)) = rest.split_at_checked(2) else {
        return Err("truncated header".into());
    };
    let len = usize::from(u16::from_le_bytes([len[0], len[1]]));
    let Some((header, data)) = rest.split_at_checked(len) else {
        return Err("truncated header".into());
    };
    let header = std::str::from_utf8(header).map_err(|_| "header is not text".to_owned())?;
    let descr = quoted_after(header, "'descr':").ok_or("header has no descr")?;
    if descr != T::DESCR {
        return Err(format!("dtype {descr}, expected {}", T::DESCR));
    }
    if !header.contains("'fortran_order': False") {
        return Err("not in C order".into());
    }
    let shape = shape_after(header).ok_or("header has no readable shape")?;
    check_shape(spec, &shape)?;
    let n = shape
        .iter()
        .try_fold(1usize, |n, &d| n.checked_mul(d))
        .ok_or("shape overflows")?;
    if n.checked_mul(T::SIZE) != Some(data.len()) {
        return Err(format!(
            "shape {shape:?} needs {n} elements of {} bytes, the member holds {} bytes",
            T::SIZE,
            data.len()
        ));
    }
    let data = data.chunks_exact(T::SIZE).map(T::from_le).collect();
    Ok(Array { shape, data })
}

/// The single-quoted string after `key` in a header dict.
fn quoted_after<'a>(header: &'a str, key: &str) -> Option<&'a str> {
    let rest = header[header.find(key)? + key.len()..].trim_start();
    let rest = rest.strip_prefix('\'')?;
    Some(&rest[..rest.find('\'')?])
}

/// The tuple after `'shape':` in a header dict.
fn shape_after(header: &str) -> Option<Vec<usize>> {
    let key = "'shape':";
    let rest = header[header.find(key)? + key.len()..].trim_start();
    let rest = rest.strip_prefix('(')?;
    let inner = &rest[..rest.find(')')?];
    inner
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().ok())
        .collect()
}

/// Checks `shape` against the description `spec.shape` (e.g. `(S, 2)`): the same rank, and the
/// fixed dimensions equal.
fn check_shape(spec: &ArraySpec, shape: &[usize]) -> Result<(), String> {
    let dims: Vec<&str> = spec
        .shape
        .trim_matches(|c| c == '(' || c == ')')
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .collect();
    let fixed_ok = dims
        .iter()
        .zip(shape)
        .all(|(d, &n)| d.parse::<usize>().map_or(true, |want| want == n));
    if dims.len() != shape.len() || !fixed_ok {
        return Err(format!("shape {shape:?}, expected {}", spec.shape));
    }
    Ok(())
}
