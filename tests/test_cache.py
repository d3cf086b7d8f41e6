"""
The dome cache (issue 15): what it stores comes back byte for byte, a
corrupt entry is a miss and is repaired, two processes share it, it stays
under its bound, and an unusable folder turns it off without an error.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import REPO
from usdlightcut.cache import (
    CACHE_VARIABLE,
    FORMAT_VERSION,
    MAGIC,
    ArrayCache,
    cache_folder,
    key_text,
    open_cache,
)
from usdlightcut.cli import build_parser
from usdlightcut.cli.convert import conversion_options
from usdlightcut.errors import BadInputError
from usdlightcut.options import ConvertOptions

KEY = {"dome": "sha256:" + "ab" * 32, "normals": 1500, "block": [4, 8]}


def table(seed=7, shape=(64, 128)):
    return {"sums": np.random.default_rng(seed).random(shape), "rows": np.arange(shape[0], dtype=np.int32)}


def same(found, arrays):
    """The same names, dtypes, shapes and bytes."""
    return found is not None and list(found) == list(arrays) and all(
        found[name].dtype == np.asarray(arrays[name]).dtype and found[name].shape == np.shape(arrays[name])
        and found[name].tobytes() == np.asarray(arrays[name]).tobytes() for name in arrays)


@pytest.fixture
def cache(tmp_path):
    return ArrayCache(str(tmp_path / "cache"))


def entry_bytes(cache, kind="table", key=KEY):
    with open(cache.path(kind, key), "rb") as file:
        return bytearray(file.read())


def write_entry(cache, data, kind="table", key=KEY):
    with open(cache.path(kind, key), "wb") as file:
        file.write(data)


def resealed(data):
    """An entry's bytes with a fresh checksum: a tamperer who knows the format."""
    return data[:-32] + hashlib.sha256(data[:-32]).digest()


def header_of(data):
    length = int.from_bytes(data[len(MAGIC):len(MAGIC) + 8], "little")
    return json.loads(bytes(data[len(MAGIC) + 8:len(MAGIC) + 8 + length])), length


class TestRoundTrip:
    def test_every_dtype_and_shape_comes_back_byte_for_byte(self, cache):
        arrays = {
            "f64": np.random.default_rng(1).random((5, 7)), "f32": np.linspace(0, 1, 9, dtype=np.float32),
            "f16": np.array([1.5, -2.0], np.float16), "i64": np.array([-(2**40), 3]),
            "u8": np.arange(7, dtype=np.uint8),
            "bool": np.array([True, False, True]), "c128": np.array([1 + 2j]), "big": np.arange(4, dtype=">f4"),
            "scalar": np.float64(0.25), "empty": np.zeros((0, 3), np.float32),
            "strided": np.arange(12.0).reshape(3, 4).T, "nan": np.array([np.nan, np.inf, -0.0]),
        }
        assert cache.put("table", KEY, arrays)
        found = cache.get("table", KEY)
        assert same(found, arrays)
        assert found["scalar"].shape == () and found["big"].dtype.str == ">f4"
        found["f64"][0, 0] = 42.0  # writable: the caller owns what it got
        assert cache.get("table", KEY)["f64"][0, 0] == arrays["f64"][0, 0]
        assert (cache.hits, cache.misses, cache.rejected) == (2, 0, 0)

    def test_the_key_is_canonical(self, cache):
        cache.put("table", {"a": 1, "b": [0.1, "x"]}, table())
        assert same(cache.get("table", {"b": (0.1, "x"), "a": 1}), table())

    @pytest.mark.parametrize("kind, key", [("table", {**KEY, "normals": 1501}), ("truth", KEY),
                                           ("table", {**KEY, "block": [4, 8.5]}), ("table", {})])
    def test_another_kind_or_key_misses(self, cache, kind, key):
        cache.put("table", KEY, table())
        assert cache.get(kind, key) is None and cache.misses == 1 and cache.rejected == 0

    def test_another_format_misses(self, cache, monkeypatch):
        cache.put("table", KEY, table())
        monkeypatch.setattr("usdlightcut.cache.FORMAT_VERSION", FORMAT_VERSION + 1)
        assert cache.get("table", KEY) is None

    def test_a_put_replaces_the_entry(self, cache):
        cache.put("table", KEY, table(1))
        cache.put("table", KEY, table(2))
        assert same(cache.get("table", KEY), table(2))

    def test_the_file_format(self, cache):
        cache.put("table", KEY, table())
        data = entry_bytes(cache)
        header, length = header_of(data)
        assert data.startswith(MAGIC) and (len(MAGIC) + 8 + length) % 64 == 0
        assert header["format"] == FORMAT_VERSION and header["key"] == key_text("table", KEY)
        assert [a["name"] for a in header["arrays"]] == ["sums", "rows"]
        assert hashlib.sha256(data[:-32]).digest() == data[-32:]
        assert os.path.basename(cache.path("table", KEY)) == (
            "table." + hashlib.sha256(key_text("table", KEY).encode()).hexdigest() + ".arrays")


class TestCorruptEntries:
    """A corrupt entry is a miss, removed; the next put repairs it."""

    def corrupt_then_repair(self, cache, data):
        write_entry(cache, data)
        assert cache.get("table", KEY) is None
        assert cache.rejected == 1 and not os.path.exists(cache.path("table", KEY))
        assert cache.put("table", KEY, table())
        assert same(cache.get("table", KEY), table())

    @pytest.mark.parametrize("keep", [0, 5, len(MAGIC) + 8, 300, -33, -1])
    def test_a_truncated_entry(self, cache, keep):
        cache.put("table", KEY, table())
        self.corrupt_then_repair(cache, entry_bytes(cache)[:keep])

    @pytest.mark.parametrize("where", [0, len(MAGIC) + 2, 100, -5000, -40, -1])
    def test_a_flipped_byte(self, cache, where):
        cache.put("table", KEY, table())
        data = entry_bytes(cache)
        data[where] ^= 0x01
        self.corrupt_then_repair(cache, data)

    def test_bytes_appended(self, cache):
        cache.put("table", KEY, table())
        self.corrupt_then_repair(cache, entry_bytes(cache) + b"\0")

    def test_another_keys_entry_under_this_name(self, cache):
        # A renamed (or copied) file is whole and checksummed, but its stored key is another's.
        other = {**KEY, "normals": 96}
        cache.put("table", other, table(3))
        self.corrupt_then_repair(cache, entry_bytes(cache, key=other))

    @pytest.mark.parametrize("change", ["object dtype", "structured dtype", "shape too big", "negative shape",
                                        "offset outside", "format", "not json"])
    def test_a_resealed_header_that_lies(self, cache, change):
        # Even with a valid checksum, the header is checked: no objects, nothing outside the payload.
        cache.put("table", KEY, table())
        data = entry_bytes(cache)
        header, length = header_of(data)
        first = header["arrays"][0]
        if change == "object dtype":
            first["dtype"] = "|O"
            first["nbytes"] = 64 * 128 * np.dtype(object).itemsize
        elif change == "structured dtype":
            first["dtype"] = [["x", "<f8"]]
        elif change == "shape too big":
            first["shape"], first["nbytes"] = [64, 4096], 64 * 4096 * 8
        elif change == "negative shape":
            first["shape"], first["nbytes"] = [-64, -128], 64 * 128 * 8
        elif change == "offset outside":
            first["offset"] = len(data)
        elif change == "format":
            header["format"] = FORMAT_VERSION + 1
        text = json.dumps(header, separators=(",", ":")).encode() if change != "not json" else b"{" * 10
        assert len(text) <= length
        start = len(MAGIC) + 8
        data[start:start + length] = text + b" " * (length - len(text))
        self.corrupt_then_repair(cache, resealed(data))

    def test_garbage_an_empty_file_and_a_folder_in_its_place(self, cache):
        for data in (b"", b"\0" * 10_000, os.urandom(10_000), MAGIC + b"\xff" * 8 + b"x" * 40):
            write_entry(cache, data)
            assert cache.get("table", KEY) is None
        os.mkdir(cache.path("table", KEY))
        assert cache.get("table", KEY) is None and cache.put("table", KEY, table()) is False

    def test_an_unreadable_entry(self, cache):
        if os.geteuid() == 0:
            pytest.skip("root reads a file of mode 000")
        cache.put("table", KEY, table())
        os.chmod(cache.path("table", KEY), 0)
        assert cache.get("table", KEY) is None
        assert cache.put("table", KEY, table()) and same(cache.get("table", KEY), table())


#: One process's share of the concurrency test: put and get one entry, many times.
WORKER = """
import hashlib, sys
import numpy as np
from usdlightcut.cache import ArrayCache
folder, rounds, max_bytes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
cache = ArrayCache(folder, max_bytes=max_bytes)
arrays = {"sums": np.random.default_rng(7).random((256, 512)), "rows": np.arange(256, dtype=np.int32)}
print("ready", flush=True)
sys.stdin.readline()  # every process starts its rounds at once, not one after another's import
if sys.argv[5] == "read":  # its rounds while the writer writes: not all done before the writer's first put
    import glob, os, time
    deadline = time.monotonic() + 60
    while not glob.glob(os.path.join(folder, "table.*.arrays")) and time.monotonic() < deadline:
        time.sleep(0.001)
for i in range(rounds):
    key = {"dome": "d", "entry": i % int(sys.argv[4])}
    if sys.argv[5] == "write":
        assert cache.put("table", key, arrays)
    found = cache.get("table", key)
    if found is None:
        # Under eviction a get may lose the race (a miss), never read garbage.
        assert sys.argv[6] == "may-miss"
        continue
    assert list(found) == ["sums", "rows"]
    assert all(found[n].tobytes() == arrays[n].tobytes() and found[n].dtype == arrays[n].dtype for n in arrays)
print(cache.hits, cache.misses, cache.rejected)
"""


def run_together(*argvs):
    """Run one worker per argv, released together once all are ready; their (hits, misses, rejected)."""
    processes = [subprocess.Popen([sys.executable, "-c", WORKER, *map(str, argv)], cwd=REPO, text=True,
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
                 for argv in argvs]
    for process in processes:
        assert process.stdout.readline() == "ready\n", process.communicate()[1]
    for process in processes:
        process.stdin.write("go\n")
        process.stdin.flush()
    results = [process.communicate(timeout=300) + (process.returncode,) for process in processes]
    for out, err, code in results:
        assert code == 0, err
    return [tuple(int(n) for n in out.split()) for out, _, _ in results]


class TestConcurrency:
    def test_two_processes_writing_and_reading_one_entry(self, tmp_path):
        folder = tmp_path / "cache"
        counts = run_together(*[(folder, 100, 2**30, 1, "write", "must-hit")] * 2)
        assert counts == [(100, 0, 0)] * 2  # every get a hit, never a rejected entry
        assert [name for name in os.listdir(folder) if name.endswith(".tmp")] == []

    def test_a_reader_racing_an_evicting_writer(self, tmp_path):
        # Entries of 1 MiB under a 2.5 MiB bound: the writer evicts all the time, the reader reads on.
        folder = tmp_path / "cache"
        bound = 5 * 2**19
        writer, reader = run_together((folder, 100, bound, 6, "write", "may-miss"),
                                      (folder, 200, bound, 6, "read", "may-miss"))
        assert writer[2] == reader[2] == 0  # no entry ever failed its checks
        assert writer[0] > 0 and reader[0] > 0
        assert sum(os.path.getsize(folder / name) for name in os.listdir(folder)) <= bound


class TestEviction:
    def test_the_least_recently_used_go_first(self, tmp_path):
        cache = ArrayCache(str(tmp_path / "cache"))
        cache.put("table", KEY, table())
        one = os.path.getsize(cache.path("table", KEY))
        os.remove(cache.path("table", KEY))
        cache.max_bytes = int(3.5 * one)  # room for three entries
        keys = [{"dome": name} for name in "abcd"]
        past = time.time() - 1000
        for i, key in enumerate(keys[:3]):
            cache.put("table", key, table())
            os.utime(cache.path("table", key), (past + i, past + i))
        assert cache.get("table", keys[0]) is not None  # a hit makes a the most recently used
        cache.put("table", keys[3], table())
        present = [key["dome"] for key in keys if os.path.exists(cache.path("table", key))]
        assert present == ["a", "c", "d"]
        assert sum(os.path.getsize(entry.path) for entry in os.scandir(cache.folder)) <= cache.max_bytes

    def test_an_entry_larger_than_the_bound_is_not_kept(self, tmp_path):
        cache = ArrayCache(str(tmp_path), max_bytes=10_000)
        assert cache.put("table", KEY, table()) is False and cache.get("table", KEY) is None
        assert ArrayCache(str(tmp_path), max_bytes=0).put("table", KEY, {}) is False

    def test_only_our_files_are_removed(self, tmp_path):
        cache = ArrayCache(str(tmp_path), max_bytes=100_000)  # one entry of 66 kB; other files not counted
        digest = "0" * 64
        stale, fresh = tmp_path / f".table.{digest}.x1.tmp", tmp_path / f".table.{digest}.x2.tmp"
        foreign = [tmp_path / "notes.txt", tmp_path / f"table.{digest}.arrays.bak"]
        for path in [stale, fresh, *foreign]:
            path.write_bytes(b"\0" * 2**20)
        os.utime(stale, (time.time() - 7200,) * 2)
        for seed in range(4):
            cache.put("table", {"dome": seed}, table(seed))
        assert not stale.exists() and fresh.exists() and all(path.exists() for path in foreign)
        assert len([name for name in os.listdir(tmp_path) if name.endswith(".arrays")]) == 1


class TestAnUnusableFolder:
    def test_a_folder_that_cannot_be_created(self, tmp_path):
        (tmp_path / "file").write_text("not a folder")
        cache = ArrayCache(str(tmp_path / "file" / "cache"))
        assert not cache.enabled and cache.folder is None
        assert cache.put("table", KEY, table()) is False and cache.get("table", KEY) is None

    def test_a_read_only_folder(self, tmp_path):
        if os.geteuid() == 0:
            pytest.skip("root writes in a folder of mode 0o500")
        folder = tmp_path / "cache"
        folder.mkdir(mode=0o500)
        try:
            cache = ArrayCache(str(folder))
            assert not cache.enabled and cache.put("table", KEY, table()) is False
        finally:
            folder.chmod(0o700)

    def test_a_folder_gone_after_opening(self, tmp_path):
        cache = ArrayCache(str(tmp_path / "cache"))
        os.rmdir(cache.folder)
        assert cache.enabled and cache.put("table", KEY, table()) is False and cache.get("table", KEY) is None

    def test_a_failed_write_leaves_no_temporary(self, tmp_path, monkeypatch):
        cache = ArrayCache(str(tmp_path))
        monkeypatch.setattr("usdlightcut.cache.os.replace", lambda *_: (_ for _ in ()).throw(OSError("disk full")))
        assert cache.put("table", KEY, table()) is False and os.listdir(tmp_path) == []

    def test_the_disabled_cache_checks_what_it_is_given(self):
        cache = ArrayCache(None)
        assert not cache.enabled and cache.path("table", KEY) is None and cache.put("table", KEY, table()) is False
        with pytest.raises(ValueError):
            cache.get("a/b", KEY)
        with pytest.raises(ValueError):
            cache.put("table", KEY, {"names": np.array(["x"])})


class TestBadInputs:
    @pytest.mark.parametrize("arrays", [{"o": np.array([None])}, {"s": np.array(["x"])},
                                        {"r": np.zeros(2, [("x", "<f8")])}, {"t": np.array([1], "M8[s]")}])
    def test_only_booleans_and_numbers_are_stored(self, cache, arrays):
        with pytest.raises(ValueError, match="booleans and numbers"):
            cache.put("table", KEY, arrays)

    @pytest.mark.parametrize("kind, key, error", [("a/b", KEY, ValueError), ("", KEY, ValueError),
                                                  ("table", {"x": float("nan")}, ValueError),
                                                  ("table", {"x": object()}, TypeError)])
    def test_a_bad_kind_or_key(self, cache, kind, key, error):
        with pytest.raises(error):
            cache.get(kind, key)

    @pytest.mark.parametrize("max_bytes", [-1, 1.5, True])
    def test_a_bad_bound(self, tmp_path, max_bytes):
        with pytest.raises(ValueError, match="max_bytes"):
            ArrayCache(str(tmp_path), max_bytes=max_bytes)


class TestTheFolder:
    def test_the_variable_moves_it(self, tmp_path, monkeypatch):
        monkeypatch.setenv(CACHE_VARIABLE, str(tmp_path / "moved"))
        cache = open_cache()
        assert cache.enabled and cache.folder == str(tmp_path / "moved") and os.path.isdir(cache.folder)
        assert cache_folder() == str(tmp_path / "moved")

    def test_a_relative_folder_is_made_absolute(self, tmp_path, monkeypatch):
        monkeypatch.chdir(tmp_path)
        assert cache_folder({CACHE_VARIABLE: "here"}) == str(tmp_path / "here")

    @pytest.mark.parametrize("value", ["off", "OFF", " off "])
    def test_off_turns_it_off(self, value):
        assert cache_folder({CACHE_VARIABLE: value}) is None
        assert not open_cache(environ={CACHE_VARIABLE: value}).enabled

    def test_no_cache_turns_it_off(self, tmp_path):
        assert not open_cache(False, environ={CACHE_VARIABLE: str(tmp_path)}).enabled

    @pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the XDG convention is Linux's")
    @pytest.mark.parametrize("value", [None, "", "  "])
    def test_the_default_is_the_users_cache_folder(self, tmp_path, monkeypatch, value):
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
        environ = {} if value is None else {CACHE_VARIABLE: value}
        assert cache_folder(environ) == str(tmp_path / "xdg" / "usdlightcut")
        monkeypatch.delenv("XDG_CACHE_HOME")
        assert cache_folder(environ) == os.path.expanduser("~/.cache/usdlightcut")


class TestOptions:
    def test_no_cache_on_the_command_line(self):
        parse = build_parser().parse_args
        assert conversion_options(parse(["convert", "stage.usda"])).cache is True
        assert conversion_options(parse(["convert", "stage.usda", "--no-cache"])).cache is False

    def test_the_option_is_a_boolean(self):
        assert ConvertOptions(cache=np.bool_(False)).checked().cache is False
        with pytest.raises(BadInputError, match="cache must be True or False"):
            ConvertOptions(cache="false").checked()
