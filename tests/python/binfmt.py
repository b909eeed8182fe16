"""Readers of the three shared-library formats the FMUs ship (ELF, PE/COFF, Mach-O), with no
tool from the machine: what each binary exports, what it imports, its architecture and, for
macOS, its install name and minimum OS. Written from the formats' public specifications (the
System V ABI's ELF chapters, Microsoft's PE format page, Apple's mach-o/loader.h), for
tests/python/test_platforms.py."""
import hashlib
import struct

# ------------------------------------------------------------------------------------ ELF
ELF_MACHINES = {62: "x86_64", 183: "aarch64"}
SHT_DYNSYM, SHT_DYNAMIC = 11, 6
DT_NEEDED = 1


def _elf_sections(elf: bytes):
    assert elf[:4] == b"\x7fELF" and elf[4] == 2 and elf[5] == 1, "not an ELF64 LE file"
    shoff, = struct.unpack_from("<Q", elf, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", elf, 0x3A)
    # (name, type, flags, addr, offset, size, link, info, addralign, entsize)
    return [struct.unpack_from("<IIQQQQIIQQ", elf, shoff + k * shentsize) for k in range(shnum)]


def _cstr(data: bytes, at: int) -> str:
    return data[at:data.index(b"\0", at)].decode()


def elf_machine(elf: bytes) -> str:
    machine, = struct.unpack_from("<H", elf, 0x12)
    return ELF_MACHINES.get(machine, f"machine {machine}")


def elf_exports(elf: bytes) -> set:
    """The dynamic symbols the library defines with global or weak binding and default or
    protected visibility: what dlsym finds in it."""
    sections = _elf_sections(elf)
    names = set()
    for (_, sh_type, _, _, off, size, link, _, _, entsize) in sections:
        if sh_type != SHT_DYNSYM:
            continue
        strtab = sections[link][4]
        for k in range(1, size // entsize):
            st_name, st_info, st_other, st_shndx, _, _ = struct.unpack_from(
                "<IBBHQQ", elf, off + k * entsize)
            binding, visibility = st_info >> 4, st_other & 3
            if st_shndx != 0 and binding in (1, 2) and visibility in (0, 3):
                names.add(_cstr(elf, strtab + st_name))
    return names


def elf_needed(elf: bytes) -> list:
    """The DT_NEEDED libraries."""
    sections = _elf_sections(elf)
    out = []
    for (_, sh_type, _, _, off, size, link, _, _, _) in sections:
        if sh_type != SHT_DYNAMIC:
            continue
        strtab = sections[link][4]
        for k in range(size // 16):
            tag, val = struct.unpack_from("<qQ", elf, off + 16 * k)
            if tag == 0:
                break
            if tag == DT_NEEDED:
                out.append(_cstr(elf, strtab + val))
    return out


# ------------------------------------------------------------------------------------- PE
PE_MACHINES = {0x8664: "x86_64", 0xAA64: "aarch64", 0x14C: "i386"}


class Pe:
    """A PE32+ image: its machine, characteristics, exports and imports."""

    def __init__(self, data: bytes):
        assert data[:2] == b"MZ", "no DOS header"
        pe, = struct.unpack_from("<I", data, 0x3C)
        assert data[pe:pe + 4] == b"PE\0\0", "no PE signature"
        coff = pe + 4
        machine, nsections, _, _, _, opt_size, self.characteristics = struct.unpack_from(
            "<HHIIIHH", data, coff)
        self.machine = PE_MACHINES.get(machine, hex(machine))
        opt = coff + 20
        magic, = struct.unpack_from("<H", data, opt)
        assert magic == 0x20B, "not PE32+"
        ndirs, = struct.unpack_from("<I", data, opt + 108)
        self.dirs = [struct.unpack_from("<II", data, opt + 112 + 8 * k) for k in range(ndirs)]
        sec = opt + opt_size
        # (virtual size, virtual address, raw size, raw pointer)
        self.sections = [struct.unpack_from("<IIII", data, sec + 40 * k + 8)
                         for k in range(nsections)]
        self.data = data

    def offset(self, rva: int) -> int:
        for (vsize, va, rsize, raw) in self.sections:
            if va <= rva < va + max(vsize, rsize):
                return raw + rva - va
        raise ValueError(f"RVA {rva:#x} in no section")

    def _str(self, rva: int) -> str:
        return _cstr(self.data, self.offset(rva))

    @property
    def is_dll(self) -> bool:
        return bool(self.characteristics & 0x2000)

    def exports(self) -> set:
        rva, size = self.dirs[0]
        if size == 0:
            return set()
        o = self.offset(rva)
        nnames, = struct.unpack_from("<I", self.data, o + 24)
        names_rva, = struct.unpack_from("<I", self.data, o + 32)
        names = self.offset(names_rva)
        return {self._str(struct.unpack_from("<I", self.data, names + 4 * k)[0])
                for k in range(nnames)}

    def imports(self) -> list:
        """The imported DLLs, the delay-loaded ones included."""
        out = []
        for index, entry, name_at in ((1, 20, 12), (13, 32, 4)):
            if index >= len(self.dirs) or self.dirs[index][1] == 0:
                continue
            o = self.offset(self.dirs[index][0])
            while True:
                desc = self.data[o:o + entry]
                if desc == b"\0" * entry:
                    break
                out.append(self._str(struct.unpack_from("<I", desc, name_at)[0]))
                o += entry
        return out


# ---------------------------------------------------------------------------------- Mach-O
MACHO_CPUS = {0x01000007: "x86_64", 0x0100000C: "arm64"}
LC_LOAD_DYLIB, LC_ID_DYLIB, LC_VERSION_MIN_MACOSX = 0xC, 0xD, 0x24
LC_BUILD_VERSION, LC_DYLD_INFO_ONLY, LC_DYLD_EXPORTS_TRIE = 0x32, 0x80000022, 0x80000033
LC_REEXPORT_DYLIB, LC_LOAD_WEAK_DYLIB = 0x8000001F, 0x80000018
LC_CODE_SIGNATURE, LC_SEGMENT_64 = 0x1D, 0x19
PLATFORM_MACOS = 1


def macho_slices(data: bytes) -> list:
    """The thin Mach-O files of a universal file (or the file itself when it is thin)."""
    magic, = struct.unpack_from(">I", data, 0)
    if magic == 0xCAFEBABE:
        n, = struct.unpack_from(">I", data, 4)
        out = []
        for k in range(n):
            _, _, off, size, _ = struct.unpack_from(">IIIII", data, 8 + 20 * k)
            out.append(data[off:off + size])
        return out
    return [data]


def _uleb(data: bytes, at: int):
    value = shift = 0
    while True:
        b = data[at]
        at += 1
        value |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            return value, at


def _version(v: int) -> tuple:
    return (v >> 16, (v >> 8) & 0xFF, v & 0xFF)


class MachO:
    """A thin 64-bit Mach-O dynamic library."""

    def __init__(self, data: bytes):
        magic, cpu, _, filetype, ncmds, _, _, _ = struct.unpack_from("<IIIIIIII", data, 0)
        assert magic == 0xFEEDFACF, "not a thin 64-bit little-endian Mach-O file"
        self.cpu = MACHO_CPUS.get(cpu, hex(cpu))
        self.filetype = filetype  # 6: MH_DYLIB
        self.install_name = None
        self.platform = None
        self.minos = None
        self.dylibs = []
        self._trie = None
        self.signature = None
        self.sections = []
        at = 32
        for _ in range(ncmds):
            cmd, size = struct.unpack_from("<II", data, at)
            if cmd in (LC_ID_DYLIB, LC_LOAD_DYLIB, LC_REEXPORT_DYLIB, LC_LOAD_WEAK_DYLIB):
                name_off, = struct.unpack_from("<I", data, at + 8)
                name = _cstr(data, at + name_off)
                if cmd == LC_ID_DYLIB:
                    self.install_name = name
                else:
                    self.dylibs.append(name)
            elif cmd == LC_BUILD_VERSION:
                self.platform, minos = struct.unpack_from("<II", data, at + 8)
                self.minos = _version(minos)
            elif cmd == LC_VERSION_MIN_MACOSX:
                self.platform = PLATFORM_MACOS
                self.minos = _version(struct.unpack_from("<I", data, at + 8)[0])
            elif cmd == LC_DYLD_INFO_ONLY:
                off, sz = struct.unpack_from("<II", data, at + 40)
                if sz:
                    self._trie = (off, sz)
            elif cmd == LC_DYLD_EXPORTS_TRIE:
                self._trie = struct.unpack_from("<II", data, at + 8)
            elif cmd == LC_CODE_SIGNATURE:
                self.signature = struct.unpack_from("<II", data, at + 8)
            elif cmd == LC_SEGMENT_64:
                nsects, = struct.unpack_from("<I", data, at + 64)
                for k in range(nsects):
                    sect = data[at + 72 + 80 * k:at + 72 + 80 * (k + 1)]
                    self.sections.append((sect[16:32].rstrip(b"\0").decode(),
                                          sect[:16].rstrip(b"\0").decode()))
            at += size
        self.data = data

    def code_directory_mismatches(self) -> list:
        """The page hashes of the code signature's SHA-256 code directory that do not match
        the file (empty when every page matches: what the kernel checks as it maps a signed
        page), and ValueError when there is no such signature."""
        if self.signature is None:
            raise ValueError("no code signature")
        off, _ = self.signature
        data = self.data
        magic, _, count = struct.unpack_from(">III", data, off)
        assert magic == 0xFADE0CC0, "not an embedded-signature super blob"
        bad = []
        for k in range(count):
            _, blob = struct.unpack_from(">II", data, off + 12 + 8 * k)
            cd = off + blob
            if struct.unpack_from(">I", data, cd)[0] != 0xFADE0C02:
                continue
            (_, _, _, _, hash_off, _, _, ncode, limit, hsize, htype, _, page_log2) = \
                struct.unpack_from(">IIIIIIIIIBBBB", data, cd)
            if htype != 2:  # CS_HASHTYPE_SHA256
                continue
            page = 1 << page_log2
            for i in range(ncode):
                want = data[cd + hash_off + i * hsize:cd + hash_off + (i + 1) * hsize]
                got = hashlib.sha256(data[i * page:min((i + 1) * page, limit)]).digest()
                if want != got:
                    bad.append(i)
            return bad
        raise ValueError("no SHA-256 code directory")

    def exports(self) -> set:
        """The names of dyld's export trie: what dlsym finds (with Mach-O's leading '_')."""
        if self._trie is None:
            return set()
        base, _ = self._trie
        data = self.data
        names = set()
        stack = [(0, "")]
        seen = set()
        while stack:
            node, prefix = stack.pop()
            if node in seen:
                raise ValueError("a loop in the export trie")
            seen.add(node)
            at = base + node
            terminal, at = _uleb(data, at)
            if terminal:
                names.add(prefix)
            at += terminal
            children = data[at]
            at += 1
            for _ in range(children):
                end = data.index(b"\0", at)
                edge = data[at:end].decode()
                child, at = _uleb(data, end + 1)
                stack.append((child, prefix + edge))
        return names
