//! A directory of still images as a frame sequence.
//!
//! Decisions:
//! - Frames are the regular files whose extension (any case) is `png`, `jpg`, `jpeg`, `pgm`,
//!   `ppm`, `pbm` or `pnm`. Everything else — other files (`notes.txt`, `labels.json`), hidden
//!   files (name starting with `.`), subdirectories — is **skipped silently**, so a frame directory
//!   may carry its metadata beside the images. A file with a frame extension that does not decode
//!   is an error naming it (it is never skipped).
//! - Order is by file name in *natural* order: runs of digits compare by value, so `f2.png` comes
//!   before `f10.png`; ties (`f02` vs `f2`) fall back to plain byte order, so the order is total and
//!   deterministic. Zero-padded names sort the same either way.
//! - The content decides the decoder, not the extension (a JPEG named `.png` still reads).
//! - Grey and RGBA images are converted to 8-bit RGB (alpha dropped).
//! - A directory without any frame file is [`VisionError::NoFrames`].

use super::RawFrames;
use crate::VisionError;
use image::RgbImage;
use std::cmp::Ordering;
use std::path::{Path, PathBuf};

/// File extensions (lower case) that count as frames.
pub const FRAME_EXTENSIONS: [&str; 7] = ["png", "jpg", "jpeg", "pgm", "ppm", "pbm", "pnm"];

/// The frame files of a directory, in frame order (see the module docs for the rules).
pub fn list_frame_files(dir: &Path) -> Result<Vec<PathBuf>, VisionError> {
    let entries = std::fs::read_dir(dir).map_err(|e| VisionError::io(dir, e))?;
    let mut files = Vec::new();
    for entry in entries {
        let entry = entry.map_err(|e| VisionError::io(dir, e))?;
        let path = entry.path();
        let file_type = entry.file_type().map_err(|e| VisionError::io(&path, e))?;
        let is_file = file_type.is_file() || (file_type.is_symlink() && path.is_file());
        if is_file && is_frame_file(&path) {
            files.push(path);
        }
    }
    files.sort_by(|a, b| natural_cmp(&file_name(a), &file_name(b)));
    Ok(files)
}

fn file_name(path: &Path) -> String {
    path.file_name().map(|name| name.to_string_lossy().into_owned()).unwrap_or_default()
}

fn is_frame_file(path: &Path) -> bool {
    let name = file_name(path);
    if name.starts_with('.') {
        return false;
    }
    path.extension()
        .and_then(|ext| ext.to_str())
        .is_some_and(|ext| FRAME_EXTENSIONS.iter().any(|known| ext.eq_ignore_ascii_case(known)))
}

/// Natural order of two names: digit runs by numeric value, everything else by byte; ties by
/// plain byte order.
pub fn natural_cmp(a: &str, b: &str) -> Ordering {
    let (a_bytes, b_bytes) = (a.as_bytes(), b.as_bytes());
    let (mut i, mut j) = (0, 0);
    while i < a_bytes.len() && j < b_bytes.len() {
        if a_bytes[i].is_ascii_digit() && b_bytes[j].is_ascii_digit() {
            let a_end = digit_run_end(a_bytes, i);
            let b_end = digit_run_end(b_bytes, j);
            let a_digits = strip_leading_zeros(&a_bytes[i..a_end]);
            let b_digits = strip_leading_zeros(&b_bytes[j..b_end]);
            let by_value = a_digits.len().cmp(&b_digits.len()).then_with(|| a_digits.cmp(b_digits));
            if by_value != Ordering::Equal {
                return by_value;
            }
            i = a_end;
            j = b_end;
        } else {
            let by_byte = a_bytes[i].cmp(&b_bytes[j]);
            if by_byte != Ordering::Equal {
                return by_byte;
            }
            i += 1;
            j += 1;
        }
    }
    (a_bytes.len() - i).cmp(&(b_bytes.len() - j)).then_with(|| a.cmp(b))
}

fn digit_run_end(bytes: &[u8], start: usize) -> usize {
    let mut end = start;
    while end < bytes.len() && bytes[end].is_ascii_digit() {
        end += 1;
    }
    end
}

fn strip_leading_zeros(digits: &[u8]) -> &[u8] {
    let zeros = digits.iter().take_while(|&&d| d == b'0').count();
    &digits[zeros..]
}

/// Decodes one image file into 8-bit RGB; `frame` is only used in the error.
pub fn read_rgb(path: &Path, frame: usize) -> Result<RgbImage, VisionError> {
    let decode_error = |source| VisionError::Decode { path: path.to_path_buf(), frame, source };
    let reader = image::ImageReader::open(path).map_err(|e| VisionError::io(path, e))?;
    let reader = reader.with_guessed_format().map_err(|e| VisionError::io(path, e))?;
    let image = reader.decode().map_err(decode_error)?;
    Ok(image.into_rgb8())
}

/// The frames of one directory, decoded lazily.
pub(crate) struct DirectoryFrames {
    files: Vec<PathBuf>,
    next: usize,
}

impl DirectoryFrames {
    /// Lists the frame files; fails if there are none.
    pub(crate) fn open(dir: &Path) -> Result<Self, VisionError> {
        let files = list_frame_files(dir)?;
        if files.is_empty() {
            return Err(VisionError::NoFrames {
                path: dir.to_path_buf(),
                detail: format!("no file with extension {}", FRAME_EXTENSIONS.join("/")),
            });
        }
        Ok(DirectoryFrames { files, next: 0 })
    }
}

impl RawFrames for DirectoryFrames {
    fn next_frame(&mut self) -> Option<Result<RgbImage, VisionError>> {
        let path = self.files.get(self.next)?;
        let result = read_rgb(path, self.next);
        self.next += 1;
        Some(result)
    }

    fn skip_frame(&mut self) -> Option<Result<(), VisionError>> {
        self.files.get(self.next)?;
        self.next += 1;
        Some(Ok(()))
    }

    fn len_hint(&self) -> Option<usize> {
        Some(self.files.len())
    }

    fn current_path(&self) -> PathBuf {
        // `next` has already moved past the frame being reported.
        let index = self.next.saturating_sub(1).min(self.files.len().saturating_sub(1));
        self.files.get(index).cloned().unwrap_or_default()
    }
}

#[cfg(test)]
mod tests {
    use super::natural_cmp;
    use std::cmp::Ordering;

    #[test]
    fn natural_order_compares_numbers_by_value() {
        assert_eq!(natural_cmp("f2.png", "f10.png"), Ordering::Less);
        assert_eq!(natural_cmp("f10.png", "f9.png"), Ordering::Greater);
        assert_eq!(natural_cmp("a.png", "b.png"), Ordering::Less);
        assert_eq!(natural_cmp("f002.png", "f2.png"), Ordering::Less);
        assert_eq!(natural_cmp("f2.png", "f2.png"), Ordering::Equal);
        assert_eq!(natural_cmp("f2", "f2a"), Ordering::Less);
    }
}
