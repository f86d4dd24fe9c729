"""Which of the three input formats a path holds, told by content, and one iterator over any.

- ``"scenario"``: TFRecord files of WOMD ``Scenario`` records (``uncompressed/scenario/...``,
  and what ``p4p-sumo synth`` writes by default);
- ``"tf_example"``: TFRecord files of WOMD ``tf.Example`` records (``uncompressed/tf_example/...``);
- ``"scenarionet"``: a ScenarioNet database folder (``dataset_summary.pkl``), its summary file,
  or one ``sd_*.pkl``.

File names are not trusted (WOMD's shards have no extension that tells the two record kinds
apart): a pickle is recognised by its opcode header, a TFRecord (plain or gzip) by a first record
whose CRCs check, and the record kind by parsing it.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

from p4p_sumo.converters import scenarionet, tf_example
from p4p_sumo.converters.tfrecord import RecordError, iter_records, read_record_at
from p4p_sumo.converters.womd_reader import decode_scenario, iter_scenarios
from p4p_sumo.errors import InputError
from p4p_sumo.scenario import Scenario

FORMATS = ("scenario", "tf_example", "scenarionet")


class UnknownFormatError(InputError):
    """A path that holds none of the three formats (one line naming it)."""


def detect_format(path: str | os.PathLike) -> str:
    """``"scenario"``, ``"tf_example"`` or ``"scenarionet"`` for a file or database folder."""
    path = Path(path)
    if path.is_dir():
        if (path / scenarionet.SUMMARY_FILE).is_file():
            return "scenarionet"
        raise UnknownFormatError(f"{path}: a folder without {scenarionet.SUMMARY_FILE} is not a ScenarioNet "
                                 "database (pass its record files instead)")
    try:
        with open(path, "rb") as fh:
            head = fh.read(2)
    except OSError as exc:
        raise UnknownFormatError(f"{path}: cannot read ({exc.strerror})") from None
    if scenarionet.is_pickle(head):
        return "scenarionet"
    try:
        first = next(iter(iter_records(path)), None)
    except (RecordError, OSError, EOFError) as exc:
        reason = exc.reason if isinstance(exc, RecordError) else str(exc)
        raise UnknownFormatError(f"{path}: neither a TFRecord file nor a ScenarioNet pickle ({reason})") from None
    if first is None:
        raise UnknownFormatError(f"{path}: an empty TFRecord file (no records to tell the format by)")
    return "tf_example" if tf_example.is_tf_example_record(first.data) else "scenario"


def is_pickle_file(path: str | os.PathLike) -> bool:
    """A ScenarioNet pickle (by its opcode header), not a TFRecord file."""
    try:
        with open(path, "rb") as fh:
            return scenarionet.is_pickle(fh.read(2))
    except OSError:
        return False


def decode_record(data: bytes, path: str | os.PathLike = "<bytes>", offset: int = 0) -> Scenario:
    """One TFRecord record, a WOMD ``Scenario`` or a WOMD ``tf.Example``, told by content."""
    if tf_example.is_tf_example_record(data):
        return tf_example.decode_tf_example(data, path, offset)
    return decode_scenario(data, path, offset)


def read_scenario_any_at(path: str | os.PathLike, offset: int) -> Scenario:
    """The scenario an index entry points at: the record at ``offset`` of a TFRecord file (either
    record kind), or the one scenario of a ScenarioNet ``sd_*.pkl`` (offset 0)."""
    if is_pickle_file(path):
        return scenarionet.read_scenarionet_file(path)
    return decode_record(read_record_at(path, offset), path, offset)


def iter_scenarios_any(path: str | os.PathLike, skip_bad: bool = False,
                       errors: list[RecordError] | None = None) -> Iterator[Scenario]:
    """Every scenario at ``path`` whatever its format (``skip_bad`` applies to record files)."""
    kind = detect_format(path)
    if kind == "scenarionet":
        yield from scenarionet.iter_scenarionet(path)
    elif kind == "tf_example":
        yield from tf_example.iter_tf_examples(path, skip_bad=skip_bad, errors=errors)
    else:
        yield from iter_scenarios(path, skip_bad=skip_bad, errors=errors)
