# SPDX-License-Identifier: MIT
"""The 512-byte header of a bagnold checkpoint (src/io/checkpoint_file.cpp), for tests that change
a checkpoint with h5py and must stamp it again so that the reader gets past size and checksum."""
import re


def fnv1a64(data):
    h = 14695981039346656037
    for byte in data:
        h = ((h ^ byte) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def reseal(path):
    """Rewrites the header from the file's body, keeping the format version it names."""
    with open(path, "r+b") as f:
        data = f.read()
        found = re.match(rb"bagnold checkpoint\nformat (\d+)\n", data[:512])
        version = int(found.group(1)) if found else 3
        body = data[512:]
        text = "bagnold checkpoint\nformat %d\nbytes %d\nfnv1a64 %016x\n" % (version, len(data), fnv1a64(body))
        f.seek(0)
        f.write(text.encode().ljust(512, b"\0"))
