//! The FMU's ZIP container, through the `zip` crate: stored (uncompressed) entries, which every
//! FMI importer reads (the standard allows store and deflate), and the DOS epoch 1980-01-01 as
//! every entry's time, so the same inputs give the same archive byte for byte.

use std::io::Write;
use zip::write::SimpleFileOptions;

/// Archive of `(name, contents)`; `None` contents make a directory entry (name ends in `/`).
pub fn stored(entries: &[(String, Option<Vec<u8>>)]) -> Result<Vec<u8>, String> {
    let options = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Stored)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let mut w = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let err = |name: &str, e: &dyn std::fmt::Display| format!("zip entry {name}: {e}");
    for (name, data) in entries {
        match data {
            None => w.add_directory(name.trim_end_matches('/'), options.unix_permissions(0o755)),
            Some(bytes) => w.start_file(name.as_str(), options).and_then(|()| Ok(w.write_all(bytes)?)),
        }
        .map_err(|e| err(name, &e))?;
    }
    Ok(w.finish().map_err(|e| err("(central directory)", &e))?.into_inner())
}

#[cfg(test)]
mod tests {
    use std::io::Read;

    #[test]
    fn entries_read_back_stored_with_the_fixed_time() {
        let entries = vec![
            ("a/".to_string(), None),
            ("a/b.txt".to_string(), Some(b"123456789".to_vec())),
            ("c.bin".to_string(), Some((0..=255u8).collect())),
        ];
        let bytes = super::stored(&entries).unwrap();
        assert_eq!(bytes, super::stored(&entries).unwrap(), "not reproducible");
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        assert_eq!(z.len(), 3);
        let names: Vec<String> = (0..3).map(|i| z.by_index(i).unwrap().name().unwrap().to_string()).collect();
        assert_eq!(names, ["a/", "a/b.txt", "c.bin"]);
        for (name, data) in &entries {
            let mut f = z.by_name(name).unwrap();
            assert_eq!(f.compression(), zip::CompressionMethod::Stored);
            assert_eq!(f.last_modified(), Some(zip::DateTime::default()));
            let mut got = Vec::new();
            f.read_to_end(&mut got).unwrap();
            assert_eq!(&got, data.as_deref().unwrap_or(&[]));
            // The stored CRC-32 against the standard check value of "123456789" (the reader
            // verifies the others against their contents as it reads them).
            if name == "a/b.txt" {
                assert_eq!(f.crc32(), 0xCBF4_3926);
            }
        }
    }
}
