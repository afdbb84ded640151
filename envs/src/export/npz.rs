//! [`NpzWriter`]: numpy's `.npz` archive (a zip of `.npy` arrays, as `numpy.savez` writes it),
//! uncompressed, with fixed timestamps so that the same data gives the same bytes.
//!
//! **Decision** (docs/DECISIONS.md): the `.npy` header is written here, after numpy's format
//! specification (NEP 1, version 1.0: magic, version, a little-endian `u16` header length, a
//! Python dict literal padded with spaces to a multiple of 64 bytes). The `npyz` crate would
//! write it too, but it parses headers with a Python-literal grammar that pulls in `pest`,
//! `stacker` and `object` for the reading side, which an exporter never uses. The pytest suite
//! reads every exported file back with numpy itself.

use std::io::{self, Seek, Write};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// An element type an `.npy` array can hold, stored little-endian.
pub(crate) trait NpyElement: Copy {
    /// numpy's type descriptor (`'<f8'`, ...).
    const DESCR: &'static str;
    /// The element's little-endian bytes.
    fn write_le(self, out: &mut Vec<u8>);
}

/// `NpyElement` for number types, written with `to_le_bytes`.
macro_rules! le_element {
    ($($t:ty => $descr:literal),*) => {$(
        impl NpyElement for $t {
            const DESCR: &'static str = $descr;
            fn write_le(self, out: &mut Vec<u8>) {
                out.extend_from_slice(&self.to_le_bytes());
            }
        }
    )*};
}

le_element!(f64 => "<f8", u64 => "<u8", i64 => "<i8", u8 => "|u1");

impl NpyElement for bool {
    const DESCR: &'static str = "|b1";
    fn write_le(self, out: &mut Vec<u8>) {
        out.push(u8::from(self));
    }
}

/// The `.npy` (version 1.0) header of a C-order array of `shape` with element type `descr`.
fn npy_header(descr: &str, shape: &[usize]) -> Vec<u8> {
    let dims = match shape {
        [] => "()".to_owned(),
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut dict = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {dims}, }}");
    // Magic (6) + version (2) + length (2) + dict + '\n' is padded to a multiple of 64.
    let unpadded = 10 + dict.len() + 1;
    dict.extend(std::iter::repeat_n(
        ' ',
        unpadded.next_multiple_of(64) - unpadded,
    ));
    dict.push('\n');
    let len = u16::try_from(dict.len()).expect("a header of a few dimensions fits in u16");
    let mut out = Vec::with_capacity(10 + dict.len());
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    out.extend_from_slice(&len.to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

/// Writes named arrays into an `.npz` archive, in the order they are added.
pub(crate) struct NpzWriter<W: Write + Seek> {
    zip: ZipWriter<W>,
    buf: Vec<u8>,
}

impl<W: Write + Seek> NpzWriter<W> {
    /// An empty archive on `inner`.
    pub(crate) fn new(inner: W) -> Self {
        Self {
            zip: ZipWriter::new(inner),
            buf: Vec::new(),
        }
    }

    /// Adds array `name` of `shape` (C order) holding `data`, whose length must be the product of
    /// `shape` (1 for a scalar).
    ///
    /// # Errors
    /// An I/O error of the underlying writer.
    pub(crate) fn add<T: NpyElement>(
        &mut self,
        name: &str,
        shape: &[usize],
        data: &[T],
    ) -> io::Result<()> {
        debug_assert_eq!(shape.iter().product::<usize>(), data.len(), "{name}");
        self.buf.clear();
        self.buf.extend(npy_header(T::DESCR, shape));
        for &x in data {
            x.write_le(&mut self.buf);
        }
        let options = SimpleFileOptions::default()
            .compression_method(CompressionMethod::Stored)
            .last_modified_time(DateTime::default())
            .large_file(self.buf.len() >= u32::MAX as usize);
        self.zip
            .start_file(format!("{name}.npy"), options)
            .map_err(io::Error::other)?;
        self.zip.write_all(&self.buf)
    }

    /// Writes the archive's central directory and returns the writer.
    ///
    /// # Errors
    /// An I/O error of the underlying writer.
    pub(crate) fn finish(self) -> io::Result<W> {
        self.zip.finish().map_err(io::Error::other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_are_padded_to_64_bytes_and_name_the_shape() {
        for shape in [&[][..], &[3], &[2, 360], &[0, 5]] {
            let h = npy_header("<f8", shape);
            assert_eq!(h.len() % 64, 0, "{shape:?}");
            assert_eq!(&h[..8], b"\x93NUMPY\x01\x00");
            assert_eq!(usize::from(u16::from_le_bytes([h[8], h[9]])), h.len() - 10);
            assert_eq!(h.last(), Some(&b'\n'));
        }
        let text = String::from_utf8_lossy(&npy_header("<u8", &[2, 3])).into_owned();
        assert!(text.contains("'descr': '<u8', 'fortran_order': False, 'shape': (2, 3), }"));
        let one = String::from_utf8_lossy(&npy_header("|b1", &[4])).into_owned();
        assert!(one.contains("'shape': (4,)"), "{one}");
    }

    #[test]
    fn an_archive_holds_each_array_as_a_stored_member() {
        let mut w = NpzWriter::new(io::Cursor::new(Vec::new()));
        w.add("t", &[3], &[0.1, 0.2, 0.3]).unwrap();
        w.add("ids", &[2, 1], &[7i64, -1]).unwrap();
        let bytes = w.finish().unwrap().into_inner();
        let mut zip = zip::ZipArchive::new(io::Cursor::new(bytes.clone())).unwrap();
        assert_eq!(zip.len(), 2);
        assert!(zip.by_name("ids.npy").is_ok());
        let mut member = Vec::new();
        io::copy(&mut zip.by_name("t.npy").unwrap(), &mut member).unwrap();
        let data = member.len() - 24;
        assert_eq!(data, npy_header("<f8", &[3]).len());
        assert_eq!(member[data..data + 8], 0.1f64.to_le_bytes());
        // The same arrays give the same bytes (no timestamps of now).
        let mut again = NpzWriter::new(io::Cursor::new(Vec::new()));
        again.add("t", &[3], &[0.1, 0.2, 0.3]).unwrap();
        again.add("ids", &[2, 1], &[7i64, -1]).unwrap();
        assert_eq!(again.finish().unwrap().into_inner(), bytes);
    }
}
