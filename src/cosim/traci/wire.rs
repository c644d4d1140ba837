//! TraCI wire format: big-endian primitives, typed values, command framing.
//!
//! A message is a 4-byte total length (itself included) followed by
//! commands. A command is a length byte (itself included; 0 followed by a
//! 4-byte length when longer than 255 bytes), the command id and its
//! content. SUMO answers each command with a status (`0x00` ok, `0x01` not
//! implemented, `0xFF` error, plus a description) and, for "get" commands,
//! a response command carrying the variable id, the object id, a type tag
//! and the value.

use super::TraciError;

/// Type tags of typed values.
pub mod tag {
    /// Unsigned byte.
    pub const UBYTE: u8 = 0x07;
    /// Signed byte.
    pub const BYTE: u8 = 0x08;
    /// 32-bit integer.
    pub const INTEGER: u8 = 0x09;
    /// 64-bit float.
    pub const DOUBLE: u8 = 0x0B;
    /// String (4-byte length + UTF-8).
    pub const STRING: u8 = 0x0C;
    /// List of strings.
    pub const STRINGLIST: u8 = 0x0E;
    /// Compound (4-byte item count + typed items).
    pub const COMPOUND: u8 = 0x0F;
    /// List of doubles.
    pub const DOUBLELIST: u8 = 0x10;
    /// 2D position (two doubles).
    pub const POSITION_2D: u8 = 0x01;
    /// 3D position (three doubles).
    pub const POSITION_3D: u8 = 0x03;
    /// Polygon (ubyte count + pairs of doubles).
    pub const POLYGON: u8 = 0x06;
}

/// Append-only big-endian writer.
#[derive(Debug, Default, Clone)]
pub struct Writer {
    /// Bytes written so far.
    pub buf: Vec<u8>,
}

impl Writer {
    /// Unsigned byte.
    pub fn u8(&mut self, v: u8) -> &mut Self {
        self.buf.push(v);
        self
    }
    /// 32-bit integer.
    pub fn i32(&mut self, v: i32) -> &mut Self {
        self.buf.extend_from_slice(&v.to_be_bytes());
        self
    }
    /// 64-bit float.
    pub fn f64(&mut self, v: f64) -> &mut Self {
        self.buf.extend_from_slice(&v.to_be_bytes());
        self
    }
    /// String (length-prefixed).
    pub fn string(&mut self, s: &str) -> &mut Self {
        self.i32(s.len() as i32);
        self.buf.extend_from_slice(s.as_bytes());
        self
    }
    /// Typed unsigned byte.
    pub fn typed_u8(&mut self, v: u8) -> &mut Self {
        self.u8(tag::UBYTE).u8(v)
    }
    /// Typed integer.
    pub fn typed_i32(&mut self, v: i32) -> &mut Self {
        self.u8(tag::INTEGER).i32(v)
    }
    /// Typed double.
    pub fn typed_f64(&mut self, v: f64) -> &mut Self {
        self.u8(tag::DOUBLE).f64(v)
    }
    /// Typed string.
    pub fn typed_string(&mut self, s: &str) -> &mut Self {
        self.u8(tag::STRING).string(s)
    }
}

/// Frame one command (`id` + `content`) with its length prefix into `out`.
pub fn frame_command(out: &mut Vec<u8>, id: u8, content: &[u8]) {
    let len = content.len() + 2;
    if len <= 255 {
        out.push(len as u8);
    } else {
        out.push(0);
        out.extend_from_slice(&((len + 4) as i32).to_be_bytes());
    }
    out.push(id);
    out.extend_from_slice(content);
}

/// Cursor over a received message.
#[derive(Debug)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader at the start of `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        Self { buf, pos: 0 }
    }
    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    /// Current offset.
    pub fn pos(&self) -> usize {
        self.pos
    }
    /// Move to offset `pos` (within the buffer).
    pub fn seek(&mut self, pos: usize) -> Result<(), TraciError> {
        if pos > self.buf.len() {
            return Err(TraciError::Protocol(format!(
                "seek to byte {pos} past the end of a {}-byte message",
                self.buf.len()
            )));
        }
        self.pos = pos;
        Ok(())
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], TraciError> {
        if self.remaining() < n {
            return Err(TraciError::Protocol(format!(
                "message truncated: needed {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            )));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    /// Unsigned byte.
    pub fn u8(&mut self) -> Result<u8, TraciError> {
        Ok(self.take(1)?[0])
    }
    /// 32-bit integer.
    pub fn i32(&mut self) -> Result<i32, TraciError> {
        let b = self.take(4)?;
        Ok(i32::from_be_bytes([b[0], b[1], b[2], b[3]]))
    }
    /// 64-bit float.
    pub fn f64(&mut self) -> Result<f64, TraciError> {
        let b = self.take(8)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(b);
        Ok(f64::from_be_bytes(a))
    }
    /// A count (non-negative 32-bit integer).
    pub fn count(&mut self) -> Result<usize, TraciError> {
        let n = self.i32()?;
        let n =
            usize::try_from(n).map_err(|_| TraciError::Protocol(format!("negative count {n}")))?;
        // every counted item (a byte, a string, a compound member) takes at
        // least one byte: a larger count is a corrupt reply, refused before
        // anything is allocated for it
        if n > self.remaining() {
            return Err(TraciError::Protocol(format!(
                "count {n} exceeds the {} bytes left in the reply",
                self.remaining()
            )));
        }
        Ok(n)
    }
    /// String.
    pub fn string(&mut self) -> Result<String, TraciError> {
        let n = self.count()?;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec())
            .map_err(|_| TraciError::Protocol("string is not UTF-8".into()))
    }
    /// String list.
    pub fn string_list(&mut self) -> Result<Vec<String>, TraciError> {
        let n = self.count()?;
        (0..n).map(|_| self.string()).collect()
    }
    /// Expect the type tag `t`.
    pub fn expect_tag(&mut self, t: u8) -> Result<(), TraciError> {
        let got = self.u8()?;
        if got != t {
            return Err(TraciError::Protocol(format!(
                "expected type tag 0x{t:02x}, got 0x{got:02x} at offset {}",
                self.pos - 1
            )));
        }
        Ok(())
    }
    /// Typed integer.
    pub fn typed_i32(&mut self) -> Result<i32, TraciError> {
        self.expect_tag(tag::INTEGER)?;
        self.i32()
    }
    /// Typed double.
    pub fn typed_f64(&mut self) -> Result<f64, TraciError> {
        self.expect_tag(tag::DOUBLE)?;
        self.f64()
    }
    /// Typed string.
    pub fn typed_string(&mut self) -> Result<String, TraciError> {
        self.expect_tag(tag::STRING)?;
        self.string()
    }
    /// Typed unsigned byte.
    pub fn typed_u8(&mut self) -> Result<u8, TraciError> {
        self.expect_tag(tag::UBYTE)?;
        self.u8()
    }
    /// Typed string list.
    pub fn typed_string_list(&mut self) -> Result<Vec<String>, TraciError> {
        self.expect_tag(tag::STRINGLIST)?;
        self.string_list()
    }
    /// A typed-integer count (a list length inside a compound), checked
    /// as [`Reader::count`].
    pub fn typed_count(&mut self) -> Result<usize, TraciError> {
        self.expect_tag(tag::INTEGER)?;
        self.count()
    }
    /// A compound header: its item count.
    pub fn compound(&mut self) -> Result<usize, TraciError> {
        self.expect_tag(tag::COMPOUND)?;
        self.count()
    }
    /// A command length prefix (1 byte, or 0 + 4 bytes); returns the
    /// length of the command's remainder after the prefix.
    pub fn command_length(&mut self) -> Result<usize, TraciError> {
        let b = self.u8()? as usize;
        if b == 0 {
            let n = self.i32()?;
            let n = usize::try_from(n)
                .map_err(|_| TraciError::Protocol(format!("negative command length {n}")))?;
            n.checked_sub(5)
                .ok_or_else(|| TraciError::Protocol(format!("command length {n} < 5")))
        } else {
            b.checked_sub(1)
                .ok_or_else(|| TraciError::Protocol("command length 0".into()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_and_long_framing_round_trip() {
        for n in [0usize, 10, 253, 254, 300, 70_000] {
            let content = vec![7u8; n];
            let mut out = Vec::new();
            frame_command(&mut out, 0xa4, &content);
            let mut r = Reader::new(&out);
            let len = r.command_length().unwrap();
            assert_eq!(len, n + 1, "content {n}");
            assert_eq!(r.u8().unwrap(), 0xa4);
            assert_eq!(r.remaining(), n);
        }
    }

    #[test]
    fn typed_values_round_trip() {
        let mut w = Writer::default();
        w.typed_i32(-5).typed_f64(2.5).typed_string("ä-b");
        let mut r = Reader::new(&w.buf);
        assert_eq!(r.typed_i32().unwrap(), -5);
        assert_eq!(r.typed_f64().unwrap(), 2.5);
        assert_eq!(r.typed_string().unwrap(), "ä-b");
        assert!(r.typed_i32().is_err(), "reading past the end is an error");
    }

    #[test]
    fn a_count_beyond_the_reply_is_refused_before_allocating() {
        // a string list claiming i32::MAX items, then 4 bytes
        let mut buf = i32::MAX.to_be_bytes().to_vec();
        buf.extend_from_slice(&[0, 0, 0, 0]);
        let err = Reader::new(&buf).string_list().unwrap_err();
        assert!(err.to_string().contains("exceeds"), "{err}");
        // the same count of what is there is read
        let mut buf = 1i32.to_be_bytes().to_vec();
        buf.extend_from_slice(&0i32.to_be_bytes());
        assert_eq!(
            Reader::new(&buf).string_list().unwrap(),
            vec![String::new()]
        );
        // a typed count (a list inside a compound) is checked the same way
        let mut w = Writer::default();
        w.typed_i32(i32::MAX);
        assert!(Reader::new(&w.buf).typed_count().is_err());
        w.typed_i32(-1);
        let mut r = Reader::new(&w.buf[5..]);
        assert!(r.typed_count().is_err(), "negative");
    }
}
