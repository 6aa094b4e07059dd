"""CSV tables in and out, streamed: named float columns read, every other column carried through.

A CSV file is read in chunks by pyarrow's reader (every cell as text; a UTF-8 byte-order mark is
accepted, blank lines are skipped, lines may end in LF, CRLF or CR alone), so that memory stays
bounded however many rows it has. A bad
cell, a short row or text that is not UTF-8 is reported with its row and its line in the file.
"""

from __future__ import annotations

import csv
import io
import re
import sys
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .errors import InputError
from .files import atomic_output, check_stop

if TYPE_CHECKING:
    import pyarrow as pa  # imported where a table is read or written: `size` needs none

#: Bytes of CSV text per chunk (about 10⁵ rows of a dynamics file).
BLOCK_BYTES = 8 << 20
#: The longest header line read, and the longest column name (a longer one is no table of ours).
HEADER_BYTES = 1 << 20
COLUMN_NAME_CHARACTERS = 256


class TableError(InputError):
    """A CSV file that cannot be used: missing column, unparsable number, short row, not UTF-8 text."""


@dataclass
class TableChunk:
    """Consecutive rows of a CSV file: their cells as text, and where they start."""

    path: str
    header: list[str]
    table: pa.Table
    first_row: int  # 0-based index of the chunk's first data row in the file

    @property
    def rows(self) -> int:
        return self.table.num_rows

    def has(self, name: str) -> bool:
        return name in self.header

    def columns(self, names: Sequence[str]) -> np.ndarray:
        """The named columns as an (N, k) float array; a bad cell names its row, line and column."""
        import pyarrow as pa
        import pyarrow.compute as pc

        missing = [n for n in names if n not in self.header]
        if missing:
            raise TableError(f"{self.path}: missing column(s) {', '.join(missing)} (found: {', '.join(self.header)})")
        out = np.empty((self.rows, len(names)))
        for k, name in enumerate(names):
            text = pc.utf8_trim_whitespace(self.table.column(self.header.index(name)))
            try:
                out[:, k] = pc.cast(text, pa.float64()).to_numpy(zero_copy_only=False)
            except pa.ArrowInvalid:
                cells = text.to_pylist()
                bad = next(r for r, cell in enumerate(cells) if not _is_number(cell))
                row = self.first_row + bad
                raise TableError(
                    f"{self.path}: row {row + 1} (line {data_line(self.path, row)}), column {name}: "
                    f"not a number: {cells[bad][:60]!r}"
                ) from None
        return out


def _is_number(cell: str) -> bool:
    import pyarrow as pa
    import pyarrow.compute as pc

    try:
        pc.cast(pa.array([cell]), pa.float64())
    except pa.ArrowInvalid:
        return False
    return True


def _records(path: str) -> Iterator[tuple[int, list[str]]]:
    """(line, cells) of every non-blank record, read slowly by Python's csv module: the error path."""
    csv.field_size_limit(sys.maxsize)
    with open(path, newline="", encoding="utf-8-sig", errors="strict") as handle:
        reader = csv.reader(handle)
        for cells in reader:
            if cells:
                yield reader.line_num, cells


def data_line(path: str, row: int) -> int:
    """The line of the file on which data row ``row`` (0-based) ends, blank lines counted."""
    for index, (line, _) in enumerate(_records(path)):
        if index == row + 1:  # record 0 is the header
            return line
    return row + 2


def read_header(path: str | Path) -> list[str]:
    """The header row, stripped; an unreadable, empty or non-UTF-8 file raises :class:`TableError`."""
    try:
        with open(path, "rb") as handle:
            head = handle.read(HEADER_BYTES + 1)
    except OSError as error:
        raise TableError(f"{path}: cannot read: {error.strerror}") from None
    line = re.split(rb"\r\n|\r|\n", head, maxsplit=1)[0]  # any line ending
    if len(line) > HEADER_BYTES:
        raise TableError(f"{path}: line 1 is longer than {HEADER_BYTES:,} bytes: not the header of a CSV table")
    if b"\0" in line:
        raise TableError(f"{path}: line 1 holds a NUL byte: not a CSV text file")
    try:
        text = line.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise TableError(f"{path}: line 1 is not UTF-8 text (byte {error.start}); save the file as UTF-8") from None
    csv.field_size_limit(sys.maxsize)
    try:
        header = [cell.strip() for cell in next(csv.reader([text]), [])]
    except csv.Error as error:
        raise TableError(f"{path}: line 1 is not a CSV header: {error}") from None
    long = next((k for k, name in enumerate(header) if len(name) > COLUMN_NAME_CHARACTERS), None)
    if long is not None:
        raise TableError(
            f"{path}: column {long + 1} of the header has a name of {len(header[long]):,} characters "
            f"(at most {COLUMN_NAME_CHARACTERS})"
        )
    if not header or header == [""]:
        raise TableError(f"{path}: empty file (a header row is needed)")
    duplicates = sorted({h for h in header if header.count(h) > 1})
    if duplicates:
        raise TableError(f"{path}: column(s) {', '.join(duplicates)} appear twice in the header")
    return header


def read_chunks(path: str | Path) -> Iterator[TableChunk]:
    """The file's data rows in chunks of about ``BLOCK_BYTES``."""
    import pyarrow as pa
    import pyarrow.csv as pacsv

    header = read_header(path)
    options = pacsv.ConvertOptions(
        column_types=dict.fromkeys(header, pa.string()), strings_can_be_null=False, quoted_strings_can_be_null=False
    )
    read = pacsv.ReadOptions(block_size=BLOCK_BYTES, column_names=header, skip_rows=1)
    first = 0
    try:
        reader = pacsv.open_csv(str(path), read_options=read, convert_options=options)
        for batch in reader:
            table = pa.Table.from_batches([batch])
            yield TableChunk(str(path), header, table, first)
            first += table.num_rows
        if first == 0:  # a header alone: one empty chunk, so that the output's header is complete
            yield TableChunk(str(path), header, reader.schema.empty_table(), 0)
    except (pa.ArrowInvalid, UnicodeDecodeError) as error:
        raise _explain(str(path), header, error) from None


def read_columns(path: str | Path, names: Sequence[str], max_rows: int | None = None) -> np.ndarray:
    """The named columns of the whole file as an (N, k) float array (errors name row, line and column);
    a file of more than ``max_rows`` rows is refused as soon as they are read."""
    parts, rows = [], 0
    for chunk in read_chunks(path):
        rows += chunk.rows
        if max_rows is not None and rows > max_rows:
            raise TableError(f"{path}: more than {max_rows:,} rows (the limit of samples; max_samples raises it)")
        parts.append(chunk.columns(names))
    return np.concatenate(parts) if parts else np.empty((0, len(names)))


def _explain(path: str, header: list[str], error: Exception) -> TableError:
    """The named error behind one of pyarrow's: a short or long row, text that is not UTF-8."""
    try:
        for index, (line, cells) in enumerate(_records(path)):
            if index and len(cells) != len(header):
                return TableError(f"{path}: row {index} (line {line}) has {len(cells)} cells, the header {len(header)}")
    except UnicodeDecodeError:
        return TableError(f"{path}: line {_first_non_utf8_line(path)} is not UTF-8 text; save the file as UTF-8")
    except csv.Error as bad:
        return TableError(f"{path}: not a CSV file the reader understands: {bad}")
    return TableError(f"{path}: cannot read as CSV: {str(error).splitlines()[0]}")


def _first_non_utf8_line(path: str) -> int:
    with open(path, "rb") as handle:
        for number, line in enumerate(handle, start=1):
            try:
                line.decode("utf-8-sig" if number == 1 else "utf-8")
            except UnicodeDecodeError:
                return number
    return 0


def transform_table(
    path: str | Path, output: str | Path, evaluate: Callable[[TableChunk], tuple[Sequence[str], np.ndarray]]
) -> int:
    """Write ``output``: every row of ``path`` with the columns ``evaluate`` adds (same-named input
    columns replaced), chunk by chunk, atomically. Returns the number of rows."""
    rows = 0
    with atomic_output(output) as handle:
        for chunk in read_chunks(path):
            check_stop()
            names, values = evaluate(chunk)
            _write_chunk(handle, chunk, names, values, with_header=rows == 0)
            rows += chunk.rows
    return rows


def _write_chunk(handle, chunk: TableChunk, names: Sequence[str], values: np.ndarray, with_header: bool) -> None:
    import pyarrow as pa
    import pyarrow.compute as pc
    import pyarrow.csv as pacsv

    keep = [h for h in chunk.header if h not in names]
    if with_header:
        handle.write(csv_text([*keep, *names], []).encode())
    arrays = [chunk.table.column(chunk.header.index(h)) for h in keep]
    arrays += [pa.array(values[:, k], type=pa.float64()) for k in range(len(names))]
    table = pa.table(arrays, names=[*keep, *names])
    # Cells unquoted, as they came, unless some cell holds a comma, a quote or a line break.
    structural = any(pc.any(pc.match_substring_regex(column, r'[,"\r\n]')).as_py() for column in arrays[: len(keep)])
    quoting = "needed" if structural else "none"
    pacsv.write_csv(table, handle, write_options=pacsv.WriteOptions(include_header=False, quoting_style=quoting))


def csv_numbers_text(header: Sequence[str], rows: Iterable[tuple[Sequence[str], Sequence[float]]]) -> str:
    """:func:`csv_text` of rows of text cells then numbers (``(cells, numbers)``), the numbers by ``repr``
    (the shortest text that reads back to the same float): the same text, the text cells quoted once
    per distinct run of them rather than the csv module's look at every cell."""
    lines = [csv_text(header, [])]
    quoted: dict[tuple[str, ...], str] = {}
    for cells, numbers in rows:
        key = tuple(cells)
        start = quoted.get(key)
        if start is None:
            start = quoted[key] = csv_text(key, [])[:-1] + ("," if key else "")
        lines.append(start + ",".join(map(repr, numbers)) + "\n")
    return "".join(lines)


def csv_text(header: Sequence[str], rows: Iterable[Sequence[str]]) -> str:
    """A CSV file's text: the header, then the rows (cells quoted where the csv module needs it)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)
    return buffer.getvalue()
