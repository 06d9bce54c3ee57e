# SPDX-License-Identifier: MIT
"""What the command-line tests share: the header of a bagnold checkpoint (src/io/checkpoint_integrity.hpp),
stamped again after a test changed the file with h5py so that the reader gets past sizes and
checksums; and the continue command a stopped run prints."""
import re
import struct

BLOCK = 1 << 20  # format 4's block of the HDF5 data


def fnv1a64(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def hdf5_end(data):
    """Where the HDF5 file behind the 512-byte user block ends: its superblock's end-of-file
    address (superblock version 0, what bagnold writes: 40 bytes into it; it counts the user block)."""
    assert data[512:520] == b"\x89HDF\r\n\x1a\n" and data[520] == 0, "not a version 0 superblock at 512"
    return struct.unpack_from("<Q", data, 512 + 40)[0]


def reseal(path):
    """Rewrites the header (and for format 4 the block table) from the file's HDF5 data, keeping
    the format version it names. h5py, writing to a file, drops what follows HDF5's end of file."""
    with open(path, "r+b") as f:
        data = f.read()
        found = re.match(rb"bagnold checkpoint\nformat (\d+)\n", data[:512])
        version = int(found.group(1)) if found else 4
        if version < 4:
            text = "bagnold checkpoint\nformat %d\nbytes %d\nfnv1a64 %016x\n" % (version, len(data), fnv1a64(data[512:]))
        else:
            end = hdf5_end(data)
            table = [fnv1a64(data[at:min(at + BLOCK, end)]) for at in range(512, end, BLOCK)]
            raw = b"".join(struct.pack("<Q", h) for h in table)
            f.seek(end)
            f.write(raw)
            f.truncate(end + len(raw))
            text = "bagnold checkpoint\nformat 4\nbytes %d\nhdf5_end %d\nblock_bytes %d\ntable_fnv1a64 %016x\n" % (
                end + len(raw), end, BLOCK, fnv1a64(struct.pack("<QQ", end, BLOCK) + raw))
        f.seek(0)
        f.write(text.encode().ljust(512, b"\0"))


def continue_command(stdout):
    """The line after "stopped at ..." (step for the chute, collision for the shear box)."""
    lines = stdout.strip().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("stopped at "):
            return lines[k + 1].strip()
    raise AssertionError("no continue command in:\n" + stdout)
