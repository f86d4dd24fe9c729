"""TFRecord framing: CRCs, corrupt and truncated records, resynchronisation, gzip."""

from __future__ import annotations

import gzip

import pytest

from p4p_sumo.converters.tfrecord import (
    RecordError,
    is_gzip_file,
    iter_records,
    masked_crc32c,
    read_record_at,
    write_records,
)

PAYLOADS = [b"first record", b"x" * 1000, b"third"]



def test_masked_crc_of_empty_is_the_mask_constant():
    # crc32c(b"") == 0, so the masked value is exactly the mask delta.
    assert masked_crc32c(b"") == 0xA282EAD8


def test_roundtrip_and_offsets(tmp_path):
    path = tmp_path / "a.tfrecord"
    offsets = write_records(path, PAYLOADS)
    records = list(iter_records(path))
    assert [r.data for r in records] == PAYLOADS
    assert [r.offset for r in records] == offsets == [0, 28, 28 + 1016]
    assert read_record_at(path, offsets[1]) == PAYLOADS[1]


def test_gzip_file_reads_the_same(tmp_path):
    path = tmp_path / "a.tfrecord.gz"
    offsets = write_records(path, PAYLOADS, compress=True)
    assert is_gzip_file(path)
    assert [r.data for r in iter_records(path)] == PAYLOADS
    assert read_record_at(path, offsets[2]) == PAYLOADS[2]


def test_gzip_output_is_deterministic(tmp_path):
    write_records(tmp_path / "a.gz", PAYLOADS, compress=True)
    write_records(tmp_path / "b.gz", PAYLOADS, compress=True)
    assert (tmp_path / "a.gz").read_bytes() == (tmp_path / "b.gz").read_bytes()


def _corrupt(path, at: int):
    raw = bytearray(path.read_bytes())
    raw[at] ^= 0xFF
    path.write_bytes(bytes(raw))


def test_data_crc_error_names_file_and_offset(tmp_path):
    path = tmp_path / "bad.tfrecord"
    offsets = write_records(path, PAYLOADS)
    _corrupt(path, offsets[1] + 12 + 5)  # inside the second record's data
    with pytest.raises(RecordError) as info:
        list(iter_records(path))
    msg = str(info.value)
    assert str(path) in msg and f"byte offset {offsets[1]}" in msg and "data CRC" in msg
    assert "\n" not in msg


def test_skip_bad_reads_the_rest_after_a_data_crc_error(tmp_path):
    path = tmp_path / "bad.tfrecord"
    offsets = write_records(path, PAYLOADS)
    _corrupt(path, offsets[1] + 12 + 5)
    errors: list[RecordError] = []
    got = [r.data for r in iter_records(path, skip_bad=True, errors=errors)]
    assert got == [PAYLOADS[0], PAYLOADS[2]]
    assert [e.offset for e in errors] == [offsets[1]]


def test_skip_bad_resynchronises_after_a_corrupt_header(tmp_path):
    path = tmp_path / "bad.tfrecord"
    offsets = write_records(path, PAYLOADS)
    _corrupt(path, offsets[1] + 2)  # the second record's length bytes
    with pytest.raises(RecordError, match="length CRC"):
        list(iter_records(path))
    errors: list[RecordError] = []
    got = [r.data for r in iter_records(path, skip_bad=True, errors=errors)]
    assert got == [PAYLOADS[0], PAYLOADS[2]]
    assert errors and errors[0].offset == offsets[1]


def test_truncated_file(tmp_path):
    path = tmp_path / "cut.tfrecord"
    write_records(path, PAYLOADS)
    raw = path.read_bytes()
    path.write_bytes(raw[:-10])
    with pytest.raises(RecordError, match="truncated") as info:
        list(iter_records(path))
    assert info.value.offset == 28 + 1016
    errors: list[RecordError] = []
    assert [r.data for r in iter_records(path, skip_bad=True, errors=errors)] == PAYLOADS[:2]
    assert len(errors) == 1


def test_truncated_header(tmp_path):
    path = tmp_path / "cut.tfrecord"
    write_records(path, PAYLOADS[:1])
    with open(path, "ab") as fh:
        fh.write(b"\x01\x02\x03")
    with pytest.raises(RecordError, match="truncated header"):
        list(iter_records(path))


def test_truncated_gzip_stream(tmp_path):
    path = tmp_path / "cut.tfrecord.gz"
    path.write_bytes(gzip.compress(b"\x00" * 5, mtime=0))
    with pytest.raises(RecordError, match="truncated"):
        list(iter_records(path))


def test_real_sample_crcs_verify(womd_sample_path):
    # The sample was written by TensorFlow: both of its CRCs must check with our masking.
    records = list(iter_records(womd_sample_path))
    assert len(records) == 1 and records[0].offset == 0
    assert len(records[0].data) == womd_sample_path.stat().st_size - 16
