"""The FMUs' binaries for every platform they carry, checked here on x86_64 Linux.

scripts/build-fmu --platforms all builds the Windows, aarch64 Linux and macOS libraries in a
pinned Debian toolchain root (scripts/platforms); this file checks what the FMUs then carry:
- every FMU holds every platform's binary in the standard's folders, and its
  documentation/build.json gives each file's SHA-256 and the toolchain that built it;
- every binary exports the FMI functions and nothing else (ELF dynamic symbols, the PE export
  table, dyld's export trie), for its own architecture; the DLL imports Windows' own DLLs
  alone; the aarch64 library needs nothing above glibc 2.17; the macOS libraries have a
  relative install name and a minimum macOS of 11.0, and the FMI 2.0 darwin64 file is the
  universal file of the FMI 3.0 x86_64-darwin and aarch64-darwin files;
- a C host (tests/host/fmu_host.c) runs a whole FMI 2.0 Co-Simulation session with each
  runnable binary: linux64 natively, the aarch64 library under qemu-aarch64 and the DLL
  under Wine (both from the toolchain root), compared with linux64: aarch64 bit-identical,
  Windows within WINDOWS_TOLERANCE (its C runtime's libm differs; see the README's platform
  table). The macOS binaries are checked, not run: nothing here runs Mach-O code.

Needs root (the toolchain root is entered with chroot); without the other platforms' binaries
in the FMU these tests are skipped with a reason that CI does not accept.
"""
import hashlib
import json
import os
import pathlib
import shutil
import struct
import subprocess
import zipfile

import pytest

import binfmt
from conftest import ROOT
from test_glibc_floor import glibc_versions, version_needs

PLATFORMS = ROOT / "scripts" / "platforms"
HOST_C = ROOT / "tests" / "host" / "fmu_host.c"
FMI2_FMUS = ["KayakErgometer.fmu", "KayakPaddler.fmu", "AirBrakeErgometer.fmu"]
FMI2_FOLDERS = {"linux64": ".so", "aarch64-linux": ".so", "win64": ".dll", "darwin64": ".dylib"}
FMI3_TUPLES = {"x86_64-linux": ".so", "aarch64-linux": ".so", "x86_64-windows": ".dll",
               "x86_64-darwin": ".dylib", "aarch64-darwin": ".dylib"}

# The FMI 2.0 functions (the standard's section 2.1, 3.2 and 4.2: common, Model Exchange,
# Co-Simulation): the library exports these and the fmi3* functions, and nothing else.
FMI2_FUNCTIONS = set("""
fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate
fmi2Reset fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger
fmi2SetBoolean fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate
fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate
fmi2GetDirectionalDerivative fmi2EnterEventMode fmi2NewDiscreteStates
fmi2EnterContinuousTimeMode fmi2CompletedIntegratorStep fmi2SetTime fmi2SetContinuousStates
fmi2GetDerivatives fmi2GetEventIndicators fmi2GetContinuousStates
fmi2GetNominalsOfContinuousStates fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus
fmi2GetBooleanStatus fmi2GetStringStatus
""".split())

# The DLLs every 64-bit Windows has in System32 (the API sets and the C runtime msvcrt.dll
# included): the only ones the DLL may import, so that nothing has to ship beside it.
WINDOWS_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
                "bcryptprimitives.dll", "advapi32.dll", "bcrypt.dll", "shell32.dll",
                "ole32.dll", "user32.dll"}
# macOS: the system library and nothing from a build machine
MACOS_DYLIBS = {"/usr/lib/libSystem.B.dylib"}
MACOS_MIN = (11, 0)
AARCH64_NEEDED = {"libc.so.6", "libm.so.6", "libpthread.so.0", "libdl.so.2", "librt.so.1",
                  "ld-linux-aarch64.so.1"}

# The Windows outputs against linux64's: |windows - linux| <= WINDOWS_TOLERANCE * scale, the
# scale of an output being the largest of its range over the run, its largest magnitude and
# 1e-3 (so that an output that stays at 0 is compared absolutely). The DLL takes sin, cos,
# exp and pow from MinGW-w64's math library and tanh and hypot from msvcrt.dll, which differ
# from glibc's in the last bit or two; 1 000 steps of the closed loops carry that to about
# 1e-8 of an output's range (measured, the README's platform table), the bound is 100 times
# that.
WINDOWS_TOLERANCE = 1e-6


def _fmu_files(name):
    with zipfile.ZipFile(ROOT / "fmu" / name) as z:
        return {n: z.read(n) for n in z.namelist() if n.startswith(("binaries/", "documentation/build"))}


@pytest.fixture(scope="module")
def archives(fmu_path):
    out = {n: _fmu_files(n) for n in FMI2_FMUS + ["KayakErgometer3.fmu"]}
    if not any(n.startswith("binaries/win64/") for n in out["KayakErgometer.fmu"]):
        pytest.skip("the FMUs carry linux64 alone: the other platforms are built by "
                    "scripts/build-fmu --platforms all, as root")
    return out


def _binary(files, folder, identifier):
    return files[f"binaries/{folder}/{identifier}{(FMI2_FOLDERS | FMI3_TUPLES)[folder]}"]


@pytest.fixture(scope="module")
def reference(archives):
    """The exports of the linux64 library: the FMI 2.0 functions and the fmi3* ones."""
    names = binfmt.elf_exports(_binary(archives["KayakErgometer.fmu"], "linux64", "KayakErgometer"))
    assert FMI2_FUNCTIONS <= names, sorted(FMI2_FUNCTIONS - names)
    others = names - FMI2_FUNCTIONS
    assert others and all(n.startswith("fmi3") for n in others), sorted(others)[:20]
    return names


def test_every_fmu_carries_every_platform_and_records_its_build(archives):
    for name, files in archives.items():
        identifier = name[:-4].rstrip("3") if name != "KayakErgometer3.fmu" else "KayakErgometer"
        folders = FMI3_TUPLES if name.endswith("3.fmu") else FMI2_FOLDERS
        for folder, ext in folders.items():
            assert f"binaries/{folder}/{identifier}{ext}" in files, (name, folder)
        assert {n.split("/")[1] for n in files if n.startswith("binaries/")} == set(folders), name
        build = json.loads(files["documentation/build.json"])
        assert set(build["binaries"]) == set(FMI3_TUPLES), (name, sorted(build["binaries"]))
        for tuple_, b in build["binaries"].items():
            data = files.get(f"binaries/{tuple_}/{identifier}{FMI3_TUPLES[tuple_]}")
            if data is None:  # FMI 2.0: the folder of the standard's name
                folder = {"x86_64-linux": "linux64", "x86_64-windows": "win64"}.get(tuple_)
                if folder:
                    data = files[f"binaries/{folder}/{identifier}{FMI3_TUPLES[tuple_]}"]
                else:  # a slice of the universal darwin64 file
                    arch = {"x86_64-darwin": "x86_64", "aarch64-darwin": "arm64"}[tuple_]
                    fat = files[f"binaries/darwin64/{identifier}.dylib"]
                    data = next(s for s in binfmt.macho_slices(fat) if binfmt.MachO(s).cpu == arch)
            assert hashlib.sha256(data).hexdigest() == b["sha256"], (name, tuple_)
            assert b["toolchain"], (name, tuple_)
        # the cross-built ones come from the pinned Debian toolchain
        tc = build["binaries"]["x86_64-windows"]["toolchain"]
        assert tc["rustc_version"].startswith("rustc 1.85"), tc


def test_the_same_library_serves_every_model(archives):
    # one library per platform, whatever the model (fmi2Instantiate chooses by GUID)
    for folder in FMI2_FOLDERS:
        blobs = {_binary(archives[n], folder, n[:-4]) for n in FMI2_FMUS}
        assert len(blobs) == 1, folder


def test_elf_libraries_export_the_fmi_functions_alone(archives, reference):
    for folder, machine in (("linux64", "x86_64"), ("aarch64-linux", "aarch64")):
        elf = _binary(archives["KayakErgometer.fmu"], folder, "KayakErgometer")
        assert binfmt.elf_machine(elf) == machine
        assert binfmt.elf_exports(elf) == reference, folder
    fmi3 = archives["KayakErgometer3.fmu"]
    assert fmi3["binaries/aarch64-linux/KayakErgometer.so"] == \
        archives["KayakErgometer.fmu"]["binaries/aarch64-linux/KayakErgometer.so"]


def test_the_aarch64_library_keeps_the_glibc_2_17_floor(archives):
    elf = _binary(archives["KayakErgometer.fmu"], "aarch64-linux", "KayakErgometer")
    versions = glibc_versions(version_needs(elf))
    assert versions and max(versions) <= (2, 17), max(versions)
    assert set(binfmt.elf_needed(elf)) <= AARCH64_NEEDED, binfmt.elf_needed(elf)


def test_the_dll_exports_the_fmi_functions_and_imports_windows_own_dlls(archives, reference):
    dll = binfmt.Pe(_binary(archives["KayakErgometer.fmu"], "win64", "KayakErgometer"))
    assert dll.machine == "x86_64" and dll.is_dll
    assert dll.exports() == reference
    imports = {i.lower() for i in dll.imports()}
    extra = {i for i in imports if i not in WINDOWS_DLLS and not i.startswith("api-ms-win-")}
    assert not extra, f"the DLL needs DLLs Windows does not have: {sorted(extra)}"
    assert "kernel32.dll" in imports
    assert archives["KayakErgometer3.fmu"]["binaries/x86_64-windows/KayakErgometer.dll"] == \
        _binary(archives["KayakErgometer.fmu"], "win64", "KayakErgometer")


def test_the_macos_libraries(archives, reference):
    fmi3 = archives["KayakErgometer3.fmu"]
    thin = {"x86_64": fmi3["binaries/x86_64-darwin/KayakErgometer.dylib"],
            "arm64": fmi3["binaries/aarch64-darwin/KayakErgometer.dylib"]}
    for arch, data in thin.items():
        m = binfmt.MachO(data)
        assert m.cpu == arch and m.filetype == 6, (arch, m.cpu, m.filetype)  # MH_DYLIB
        assert m.install_name and m.install_name.startswith("@rpath/"), m.install_name
        assert m.platform == binfmt.PLATFORM_MACOS, m.platform
        assert m.minos is not None and m.minos[:2] <= MACOS_MIN, m.minos
        assert m.exports() == {"_" + n for n in reference}, \
            sorted(m.exports() ^ {"_" + n for n in reference})[:20]
        assert set(m.dylibs) <= MACOS_DYLIBS, m.dylibs
        # the release at unload is registered by an initialiser (src/ffi/unload.rs)
        assert ("__DATA", "__mod_init_func") in m.sections or \
            ("__DATA_CONST", "__mod_init_func") in m.sections, m.sections
    # Apple silicon runs signed code only: the arm64 library carries the linker's ad-hoc
    # signature, and its page hashes are those of the file
    assert binfmt.MachO(thin["arm64"]).code_directory_mismatches() == []
    # FMI 2.0's one darwin64 file: the universal file of the two thin ones
    for name in FMI2_FMUS:
        fat = _binary(archives[name], "darwin64", name[:-4])
        assert struct.unpack_from(">I", fat)[0] == 0xCAFEBABE
        slices = binfmt.macho_slices(fat)
        assert sorted(slices) == sorted(thin.values()), name


# ---------------------------------------------------------------------------- the runs
def _in_root(args, bind, **kw):
    return subprocess.run([str(PLATFORMS), "exec", "--bind", str(bind), "--", *args],
                          capture_output=True, text=True, **kw)


@pytest.fixture(scope="module")
def runs(archives, md, tmp_path_factory):
    """The C host's output with each runnable binary: {platform: stdout}."""
    if os.geteuid() != 0:
        pytest.skip("running the Windows and aarch64 binaries needs root (the toolchain root "
                    "is entered with chroot)")
    d = tmp_path_factory.mktemp("platforms")
    with zipfile.ZipFile(ROOT / "fmu" / "KayakErgometer.fmu") as z:
        z.extractall(d / "fmu")
    vrs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    (d / "vr.txt").write_text("".join(f"{v}\n" for v in vrs))
    shutil.copy(HOST_C, d / "fmu_host.c")
    res = d / "fmu" / "resources"
    env = dict(os.environ, GLIBC_TUNABLES="glibc.malloc.tcache_count=0")
    out = {}

    # linux64, natively
    subprocess.run(["cc", "-O1", "-Wall", "-Wextra", "-o", str(d / "host-linux"), str(d / "fmu_host.c"),
                    "-ldl", "-lpthread"], check=True)
    r = subprocess.run([str(d / "host-linux"), str(d / "fmu/binaries/linux64/KayakErgometer.so"),
                        res.as_uri(), md.guid, str(d / "vr.txt")], capture_output=True, text=True,
                       env=env, timeout=600)
    out["linux64"] = (r.returncode, r.stdout, r.stderr)

    # aarch64 Linux, compiled by Zig for glibc 2.36 (mallinfo2) and run under qemu-aarch64
    zig = ROOT / ".tools" / "zig-bin" / "zig"
    subprocess.run([str(zig), "cc", "-target", "aarch64-linux-gnu.2.36", "-O1", "-o",
                    str(d / "host-aarch64"), str(d / "fmu_host.c")], check=True)
    r = _in_root(["env", "GLIBC_TUNABLES=glibc.malloc.tcache_count=0", "qemu-aarch64",
                  str(d / "host-aarch64"), str(d / "fmu/binaries/aarch64-linux/KayakErgometer.so"),
                  res.as_uri(), md.guid, str(d / "vr.txt")], d, timeout=1800)
    out["aarch64-linux"] = (r.returncode, r.stdout, r.stderr)

    # Windows, compiled by MinGW-w64 and run under Wine, the folders as Wine's drive Z:
    r = _in_root(["x86_64-w64-mingw32-gcc", "-O1", "-Wall", "-Wextra", "-o", str(d / "host.exe"),
                  str(d / "fmu_host.c")], d, timeout=600)
    assert r.returncode == 0, r.stderr

    def win(p):
        return "Z:" + str(p).replace("/", "\\")
    r = _in_root(["wine", str(d / "host.exe"), win(d / "fmu/binaries/win64/KayakErgometer.dll"),
                  "file:///Z:" + res.as_posix(), md.guid, win(d / "vr.txt")], d, timeout=1800)
    out["win64"] = (r.returncode, r.stdout, r.stderr)
    return out


def _values(stdout):
    """{step: [float]} of the VALUES lines."""
    out = {}
    for line in stdout.splitlines():
        if line.startswith("VALUES "):
            _, k, *bits = line.split()
            out[int(k)] = [struct.unpack("<d", bytes.fromhex(b)[::-1])[0] for b in bits]
    return out


@pytest.mark.parametrize("platform", ["linux64", "aarch64-linux", "win64"])
def test_the_host_runs_a_whole_session(runs, platform):
    code, stdout, stderr = runs[platform]
    assert code == 0 and stdout.rstrip().endswith("HOST OK"), f"{stdout[-3000:]}\n{stderr[-3000:]}"
    lines = stdout.splitlines()
    assert not [line for line in lines if line.startswith("FAIL")]
    n = int(next(line for line in lines if line.startswith("OUTPUTS ")).split()[1])
    assert n > 100
    values = _values(stdout)
    assert sorted(values) == list(range(0, 1001, 100))
    assert all(len(v) == n for v in values.values())
    assert all(x == x and abs(x) < 1e300 for v in values.values() for x in v), "a non-finite output"
    assert "VERSION 2.0 default" in stdout
    assert "REFUSAL wrong-guid instance=NULL" in stdout
    assert "REFUSAL step-before-init status=3" in stdout and "REFUSAL unknown-vr status=3" in stdout
    assert "repeated-steps=identical" in stdout
    assert "SMALL-STACK 200 steps compared" in stdout and "UNLOADED yes" in stdout


@pytest.mark.parametrize("platform", ["linux64", "aarch64-linux", "win64"])
def test_unloading_releases_what_the_library_holds(runs, platform):
    # per reload cycle: what the library holds once its instance is freed (its process-wide
    # tables), and what is left of it after the unload. Released, the second is what the C
    # runtime and the loader keep for themselves: 0 bytes on Linux (2.3 kB in the first
    # cycle), 4.5 to 30 kB of Wine's process heap per cycle (measured over several runs;
    # the heap walk sees Wine's own loader records too). Without the release all of the
    # ~280-340 kB would stay: the bound is a third of what is held.
    cycles = [line.split() for line in runs[platform][1].splitlines() if line.startswith("RELOAD ")]
    assert len(cycles) == 3
    print(platform, " ".join(" ".join(c[1:4]) for c in cycles))
    for _, k, held, left, _ in cycles:
        held, left = int(held.split("=")[1]), int(left.split("=")[1])
        assert held > 50_000, (platform, k, held)
        assert left < held / 3, (platform, k, held, left)


def test_aarch64_gives_the_same_bits_as_linux64(runs):
    a, b = _values(runs["linux64"][1]), _values(runs["aarch64-linux"][1])
    assert a and sorted(a) == sorted(b)
    assert _first_difference(a, b) is None, _first_difference(a, b)
    # and the state's serialised size is the same: the same layout on both
    size = [next(line for line in runs[p][1].splitlines() if line.startswith("STATE "))
            for p in ("linux64", "aarch64-linux")]
    assert size[0] == size[1]


def _first_difference(a, b):
    for k in sorted(a):
        for i, (x, y) in enumerate(zip(a[k], b[k])):
            if struct.pack("<d", x) != struct.pack("<d", y):
                return f"step {k}, output {i}: {x!r} != {y!r}"
    return None


def test_windows_agrees_with_linux64_within_the_libm_tolerance(runs):
    lin, win = _values(runs["linux64"][1]), _values(runs["win64"][1])
    n = len(lin[0])
    worst = (0.0, None)
    differ = 0
    for i in range(n):
        series = [lin[k][i] for k in sorted(lin)]
        scale = max(max(series) - min(series), max(abs(x) for x in series), 1e-3)
        for k in sorted(lin):
            err = abs(win[k][i] - lin[k][i]) / scale
            differ += win[k][i] != lin[k][i]
            if err > worst[0]:
                worst = (err, (k, i, lin[k][i], win[k][i]))
    print(f"windows vs linux64: {differ} of {n * len(lin)} values differ, "
          f"the largest by {worst[0]:.3g} of the output's scale at {worst[1]}")
    assert worst[0] <= WINDOWS_TOLERANCE, worst
