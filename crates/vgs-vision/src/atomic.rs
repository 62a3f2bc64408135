//! Atomic file writing: write to a temporary file in the target's directory, then rename.
//!
//! A reader never sees a half-written file, and a crash or error leaves the old file (if any)
//! in place. The temporary name is `.NAME.tmp-PID-N` (hidden, unique per process and call);
//! it is removed when an [`AtomicFile`] is dropped without [`AtomicFile::commit`].

use crate::VisionError;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A hidden, unique temporary path beside `path` (same directory, so the rename is atomic).
pub(crate) fn temp_path_beside(path: &Path) -> Result<PathBuf, VisionError> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| VisionError::InvalidConfig(format!("{}: not a file path", path.display())))?;
    let counter = COUNTER.fetch_add(1, Ordering::Relaxed);
    Ok(path.with_file_name(format!(".{name}.tmp-{}-{counter}", std::process::id())))
}

/// A file being written under a temporary name; [`commit`](Self::commit) moves it into place.
#[derive(Debug)]
pub struct AtomicFile {
    path: PathBuf,
    temp_path: PathBuf,
    writer: Option<BufWriter<File>>,
}

impl AtomicFile {
    /// Creates the temporary file for `path`.
    pub fn create(path: impl AsRef<Path>) -> Result<Self, VisionError> {
        let path = path.as_ref().to_path_buf();
        let temp_path = temp_path_beside(&path)?;
        let file = File::create(&temp_path).map_err(|e| VisionError::io(&temp_path, e))?;
        Ok(AtomicFile { path, temp_path, writer: Some(BufWriter::new(file)) })
    }

    /// The final path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Flushes, closes and renames the file into place (the temporary file is removed on error).
    pub fn commit(mut self) -> Result<PathBuf, VisionError> {
        let result = self.close_and_rename();
        if result.is_err() {
            let _ = std::fs::remove_file(&self.temp_path);
        }
        result
    }

    fn close_and_rename(&mut self) -> Result<PathBuf, VisionError> {
        if let Some(writer) = self.writer.take() {
            let file = writer.into_inner().map_err(|e| VisionError::io(&self.path, e.into_error()))?;
            file.sync_all().map_err(|e| VisionError::io(&self.path, e))?;
        }
        std::fs::rename(&self.temp_path, &self.path).map_err(|e| VisionError::io(&self.path, e))?;
        Ok(self.path.clone())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match self.writer.as_mut() {
            Some(writer) => writer.write(buf),
            None => Err(std::io::Error::other("file already committed")),
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match self.writer.as_mut() {
            Some(writer) => writer.flush(),
            None => Ok(()),
        }
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.writer.take().is_some() {
            let _ = std::fs::remove_file(&self.temp_path);
        }
    }
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomically(path: impl AsRef<Path>, bytes: &[u8]) -> Result<PathBuf, VisionError> {
    let mut file = AtomicFile::create(path)?;
    let path = file.path().to_path_buf();
    file.write_all(bytes).map_err(|e| VisionError::io(&path, e))?;
    file.commit()
}
