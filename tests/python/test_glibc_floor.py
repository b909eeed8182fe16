"""The glibc floor of the shipped binaries: no symbol of the Linux library in any FMU may need
a glibc newer than 2.17 (manylinux2014), so that RHEL/Rocky 7 and 8, Ubuntu 18.04/20.04 and the
cluster nodes of the same age load it. scripts/build-fmu links it with cargo-zigbuild against
glibc 2.17 stubs; this test reads the library's version needs (ELF .gnu.version_r) directly,
with no tool from the machine."""
import platform
import struct
import zipfile

import pytest

from conftest import ROOT

FLOOR = (2, 17)
FMUS = ["KayakErgometer.fmu", "KayakErgometer3.fmu", "KayakPaddler.fmu", "AirBrakeErgometer.fmu"]
SHT_GNU_VERNEED = 0x6FFFFFFE


def version_needs(elf: bytes) -> dict:
    """{library: [version names]} from the ELF64 little-endian verneed section."""
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1, "not an ELF64 LE file"
    shoff, = struct.unpack_from("<Q", elf, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", elf, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", elf, shoff + k * shentsize) for k in range(shnum)]
    needs = {}
    for (_, sh_type, _, _, off, _, link, info, _, _) in sections:
        if sh_type != SHT_GNU_VERNEED:
            continue
        strtab = sections[link][4]

        def name(o):
            s = strtab + o
            return elf[s:elf.index(b"\0", s)].decode()

        pos = off
        for _ in range(info):
            _, cnt, file_o, aux, nxt = struct.unpack_from("<HHIII", elf, pos)
            lib = name(file_o)
            apos = pos + aux
            for _ in range(cnt):
                _, _, _, vname, anext = struct.unpack_from("<IHHII", elf, apos)
                needs.setdefault(lib, []).append(name(vname))
                apos += anext
            if nxt == 0:
                break
            pos += nxt
    return needs


def glibc_versions(needs: dict) -> list:
    out = []
    for versions in needs.values():
        for v in versions:
            if v.startswith("GLIBC_") and v[6:7].isdigit():
                out.append(tuple(int(x) for x in v[6:].split(".")))
    return out


def test_the_parser_reads_the_python_interpreter():
    # a control: the interpreter running this test needs some GLIBC_ version
    import sys

    with open(sys.executable, "rb") as f:
        elf = f.read()
    if elf[:4] != b"\x7fELF":
        pytest.skip("the interpreter is not an ELF file")
    assert glibc_versions(version_needs(elf)), "no GLIBC_ version need found in the interpreter"


@pytest.mark.skipif(
    platform.system() != "Linux" or platform.machine() != "x86_64",
    reason="the glibc floor is built on x86_64 Linux only",
)
@pytest.mark.parametrize("name", FMUS)
def test_no_symbol_needs_a_glibc_newer_than_2_17(fmu_path, name):
    with zipfile.ZipFile(ROOT / "fmu" / name) as z:
        libs = [n for n in z.namelist() if n.startswith("binaries/") and n.endswith(".so")]
        assert libs, f"{name}: no Linux library"
        for lib in libs:
            versions = glibc_versions(version_needs(z.read(lib)))
            assert versions, f"{name}/{lib}: no GLIBC_ version need at all (parser?)"
            newest = max(versions)
            assert newest <= FLOOR, (
                f"{name}/{lib} needs GLIBC_{'.'.join(map(str, newest))}, above the floor "
                f"{'.'.join(map(str, FLOOR))}: build it with scripts/build-fmu (cargo-zigbuild)"
            )
