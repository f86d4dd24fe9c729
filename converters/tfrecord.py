"""TFRecord framing without TensorFlow: iterate, seek and write records, verifying both CRCs.

Each record is ``uint64 length | uint32 masked_crc32c(length) | data | uint32 masked_crc32c(data)``
(little endian). gzip-compressed files (some WOMD mirrors) are recognised by their magic bytes and
read through ``gzip``; their offsets are offsets into the decompressed stream.

Errors are ``RecordError``s whose message is one line naming the file and byte offset, so a
command can print it as is.
"""

from __future__ import annotations

import gzip
import io
import os
import struct
import zlib
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import TypeVar

import crc32c

from p4p_sumo.errors import InputError

T = TypeVar("T")

_HEADER = struct.Struct("<QI")
_FOOTER = struct.Struct("<I")
_GZIP_MAGIC = b"\x1f\x8b"
# No WOMD record comes near this (a 20 s scenario is a few MB); a larger "length" is corruption.
MAX_RECORD_BYTES = 1 << 30


class RecordError(InputError):
    """A record that cannot be read: corrupt, truncated, or not a Scenario."""

    def __init__(self, path: str | os.PathLike, offset: int, reason: str):
        self.path = os.fspath(path)
        self.offset = offset
        self.reason = reason
        super().__init__(f"{self.path}: record at byte offset {offset}: {reason}")


def masked_crc32c(data: bytes) -> int:
    """TFRecord's masked CRC-32C."""
    crc = crc32c.crc32c(data)
    return (((crc >> 15) | (crc << 17)) + 0xA282EAD8) & 0xFFFFFFFF


def is_gzip_file(path: str | os.PathLike) -> bool:
    with open(path, "rb") as fh:
        return fh.read(2) == _GZIP_MAGIC


def _open(path: str | os.PathLike) -> io.BufferedIOBase:
    if is_gzip_file(path):
        return gzip.open(path, "rb")  # type: ignore[return-value]
    return open(path, "rb")


@dataclass(frozen=True)
class Record:
    offset: int  # byte offset of the record's header (in the decompressed stream for gzip)
    data: bytes


def _read_exact(fh: io.BufferedIOBase, n: int) -> bytes:
    chunks = []
    while n > 0:
        chunk = fh.read(n)
        if not chunk:
            break
        chunks.append(chunk)
        n -= len(chunk)
    return b"".join(chunks)


#: What a damaged gzip stream raises while it is read (cut short, bad CRC, garbage inside).
_STREAM_ERRORS = (EOFError, zlib.error, gzip.BadGzipFile)


def _stream_error(path, offset: int, exc: Exception) -> RecordError:
    return RecordError(path, offset, f"gzip stream cut short or corrupt ({exc})")


def _read_at(fh: io.BufferedIOBase, path, offset: int) -> tuple[bytes, int] | None:
    """Read the record whose header starts at ``offset`` (fh positioned there).

    Returns (data, offset of the next record), or None at a clean end of file.
    Raises RecordError (also for a gzip stream that breaks inside the record).
    """
    try:
        return _read_record(fh, path, offset)
    except _STREAM_ERRORS as exc:
        raise _stream_error(path, offset, exc) from None


def _read_record(fh: io.BufferedIOBase, path, offset: int) -> tuple[bytes, int] | None:
    header = _read_exact(fh, _HEADER.size)
    if not header:
        return None
    if len(header) < _HEADER.size:
        raise RecordError(path, offset, f"truncated header ({len(header)} of 12 bytes)")
    length, length_crc = _HEADER.unpack(header)
    if masked_crc32c(header[:8]) != length_crc:
        raise RecordError(path, offset, "length CRC mismatch (corrupt record)")
    if length > MAX_RECORD_BYTES:
        raise RecordError(path, offset, f"implausible record length {length}")
    data = _read_exact(fh, length)
    footer = _read_exact(fh, _FOOTER.size)
    if len(data) < length or len(footer) < _FOOTER.size:
        raise RecordError(
            path, offset, f"truncated record (needs {length + 16} bytes, file ends first)"
        )
    (data_crc,) = _FOOTER.unpack(footer)
    if masked_crc32c(data) != data_crc:
        raise RecordError(path, offset, "data CRC mismatch (corrupt record)")
    return data, offset + _HEADER.size + length + _FOOTER.size


def _resync(buf: bytes, start: int) -> int | None:
    """First offset >= start in ``buf`` where a header with a valid length CRC begins."""
    end = len(buf) - _HEADER.size
    for pos in range(start, end + 1):
        length, length_crc = _HEADER.unpack_from(buf, pos)
        if length <= MAX_RECORD_BYTES and masked_crc32c(buf[pos : pos + 8]) == length_crc:
            return pos
    return None


def iter_records(
    path: str | os.PathLike,
    skip_bad: bool = False,
    errors: list[RecordError] | None = None,
) -> Iterator[Record]:
    """Yield every record of a TFRecord file (plain or gzip).

    Without ``skip_bad`` the first bad record raises RecordError. With it, a record with a bad
    data CRC is skipped, a bad header is resynchronised by scanning for the next valid header,
    and a truncated tail ends the file; each problem is appended to ``errors`` if given.
    """
    if not skip_bad:
        with _open(path) as fh:
            offset = 0
            while (item := _read_at(fh, path, offset)) is not None:
                yield Record(offset, item[0])
                offset = item[1]
        return
    # Tolerant mode works on the whole buffer so it can rescan after a bad header; a gzip
    # stream that breaks keeps what decompressed before the break.
    buf, broken = _read_all(path)
    stream = io.BytesIO(buf)
    offset = 0
    while offset < len(buf):
        stream.seek(offset)
        try:
            item = _read_at(stream, path, offset)
        except RecordError as exc:
            if broken is not None and "truncated" in exc.reason:  # the record the break cut into
                exc, broken = _stream_error(path, offset, broken), None
            if errors is not None:
                errors.append(exc)
            if "data CRC" in exc.reason:
                length = _HEADER.unpack_from(buf, offset)[0]
                offset += _HEADER.size + length + _FOOTER.size
                continue
            if "truncated" in exc.reason or "gzip stream" in exc.reason:
                return
            found = _resync(buf, offset + 1)
            if found is None:
                return
            offset = found
            continue
        if item is None:
            break
        yield Record(offset, item[0])
        offset = item[1]
    if broken is not None and errors is not None:  # the break fell between two records
        errors.append(_stream_error(path, len(buf), broken))


def _read_all(path: str | os.PathLike) -> tuple[bytes, Exception | None]:
    """The whole (decompressed) file, and the error that broke a gzip stream cut short or
    corrupt (then the bytes are those before the break)."""
    chunks = []
    with _open(path) as fh:
        try:
            while chunk := fh.read(1 << 16):
                chunks.append(chunk)
        except _STREAM_ERRORS as exc:
            return b"".join(chunks), exc
    return b"".join(chunks), None


def iter_decoded(path: str | os.PathLike, decode: Callable[[bytes, str | os.PathLike, int], T],
                 skip_bad: bool = False, errors: list[RecordError] | None = None) -> Iterator[T]:
    """``decode(data, path, offset)`` of every record of one file. With ``skip_bad``, records
    that fail framing or ``decode`` (a ``RecordError``) are skipped and collected in ``errors``;
    otherwise the first one raises."""
    for record in iter_records(path, skip_bad=skip_bad, errors=errors):
        try:
            yield decode(record.data, path, record.offset)
        except RecordError as exc:
            if not skip_bad:
                raise
            if errors is not None:
                errors.append(exc)


def read_record_at(path: str | os.PathLike, offset: int) -> bytes:
    """Read one record by byte offset (random access; gzip files decompress up to it)."""
    with _open(path) as fh:
        try:
            fh.seek(offset)
        except _STREAM_ERRORS as exc:
            raise _stream_error(path, offset, exc) from None
        item = _read_at(fh, path, offset)
        if item is None:
            raise RecordError(path, offset, "offset is at or past the end of the file")
        return item[0]


def write_records(path: str | os.PathLike, records: Iterable[bytes], compress: bool = False) -> list[int]:
    """Write records as a TFRecord file (gzip if ``compress``); return each record's offset.

    gzip output uses mtime 0 so the same records give byte-identical files.
    """
    offsets = []
    raw = open(path, "wb")
    out = gzip.GzipFile(filename="", fileobj=raw, mode="wb", mtime=0) if compress else raw
    try:
        pos = 0
        for data in records:
            header = struct.pack("<Q", len(data))
            out.write(header)
            out.write(struct.pack("<I", masked_crc32c(header)))
            out.write(data)
            out.write(struct.pack("<I", masked_crc32c(data)))
            offsets.append(pos)
            pos += len(data) + 16
    finally:
        if compress:
            out.close()
        raw.close()
    return offsets
