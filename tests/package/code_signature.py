"""Checks a Mach-O slice's embedded code signature the way the kernel does
before it maps a page of it: the LC_CODE_SIGNATURE blob is a SuperBlob whose
CodeDirectory holds a hash of every page of the file up to the signature
(code slots) and of the other blobs (special slots: requirements,
entitlements). Layouts from Apple's xnu osfmk/kern/cs_blobs.h; all fields
big-endian."""
import hashlib
import struct

CSMAGIC_EMBEDDED_SIGNATURE = 0xFADE0CC0
CSMAGIC_CODEDIRECTORY = 0xFADE0C02
CSSLOT_CODEDIRECTORY = 0
CSSLOT_ALTERNATE_CODEDIRECTORIES = 0x1000
CSSLOT_SIGNATURESLOT = 0x10000
CS_ADHOC = 0x2
CS_LINKER_SIGNED = 0x20000
HASHES = {1: ("sha1", 20), 2: ("sha256", 32), 3: ("sha256", 20), 4: ("sha384", 48)}


class SignatureError(ValueError):
    """The signature is missing, malformed or does not match the file."""


class CodeDirectory:
    """What a verified CodeDirectory says."""

    def __init__(self, identifier, flags, hash_name, page_size, code_limit, pages):
        self.identifier = identifier
        self.flags = flags
        self.hash_name = hash_name
        self.page_size = page_size
        self.code_limit = code_limit
        self.pages = pages

    @property
    def adhoc(self):
        return bool(self.flags & CS_ADHOC)


def verify(image, signature):
    """Verifies the signature at (offset, size) of the slice bytes `image`;
    returns its CodeDirectories, or raises SignatureError saying what is wrong."""
    if signature is None:
        raise SignatureError("no LC_CODE_SIGNATURE load command")
    offset, size = signature
    if offset + size > len(image) or size < 12:
        raise SignatureError("the signature (%d bytes at %d) lies outside the %d-byte slice" % (size, offset, len(image)))
    blob = image[offset:offset + size]
    magic, length, count = struct.unpack_from(">3I", blob, 0)
    if magic != CSMAGIC_EMBEDDED_SIGNATURE:
        raise SignatureError("the signature's magic is %#x, not an embedded SuperBlob" % magic)
    if length > size or 12 + 8 * count > length:
        raise SignatureError("the SuperBlob's length %d or count %d does not fit its %d bytes" % (length, count, size))
    blobs = {}
    for i in range(count):
        slot, at = struct.unpack_from(">2I", blob, 12 + 8 * i)
        if at + 8 > length:
            raise SignatureError("blob %d (slot %#x) starts outside the SuperBlob" % (i, slot))
        _magic, blen = struct.unpack_from(">2I", blob, at)
        if blen < 8 or at + blen > length:
            raise SignatureError("blob %d (slot %#x) of %d bytes runs outside the SuperBlob" % (i, slot, blen))
        blobs[slot] = blob[at:at + blen]
    directories = [s for s in blobs if s == CSSLOT_CODEDIRECTORY or
                   CSSLOT_ALTERNATE_CODEDIRECTORIES <= s < CSSLOT_ALTERNATE_CODEDIRECTORIES + 5]
    if CSSLOT_CODEDIRECTORY not in directories:
        raise SignatureError("the SuperBlob has no CodeDirectory")
    return [_check_directory(image, offset, blobs[s], blobs) for s in sorted(directories)]


def _check_directory(image, sig_offset, cd, blobs):
    (magic, length, version, flags, hash_offset, ident_offset, n_special, n_code, code_limit, hash_size,
     hash_type, _platform, page_log2) = struct.unpack_from(">9I4B", cd, 0)
    if magic != CSMAGIC_CODEDIRECTORY:
        raise SignatureError("a CodeDirectory's magic is %#x" % magic)
    if version >= 0x20300 and len(cd) >= 64:
        (code_limit64,) = struct.unpack_from(">Q", cd, 56)
        code_limit = code_limit64 or code_limit
    if hash_type not in HASHES or HASHES[hash_type][1] != hash_size:
        raise SignatureError("hash type %d with %d-byte hashes is not one the kernel accepts" % (hash_type, hash_size))
    name, _size = HASHES[hash_type]
    if hash_offset - n_special * hash_size < 0 or hash_offset + n_code * hash_size > length:
        raise SignatureError("the hash slots lie outside the CodeDirectory")
    # The signature covers every byte before itself and nothing after it.
    if code_limit != sig_offset:
        raise SignatureError("code limit %d is not where the signature starts (%d)" % (code_limit, sig_offset))
    page = 1 << page_log2 if page_log2 else code_limit
    if n_code != (code_limit + page - 1) // page:
        raise SignatureError("%d code slots for %d bytes in %d-byte pages" % (n_code, code_limit, page))
    for i in range(n_code):
        chunk = image[i * page:min((i + 1) * page, code_limit)]
        want = cd[hash_offset + i * hash_size:hash_offset + (i + 1) * hash_size]
        if hashlib.new(name, chunk).digest()[:hash_size] != want:
            raise SignatureError("page %d (bytes %d-%d) does not match its hash" % (i, i * page, i * page + len(chunk)))
    for slot in range(1, n_special + 1):
        want = cd[hash_offset - slot * hash_size:hash_offset - (slot - 1) * hash_size]
        got = blobs.get(slot)
        if got is None:
            if want != bytes(hash_size):
                raise SignatureError("special slot -%d has a hash but its blob is missing" % slot)
        elif hashlib.new(name, got).digest()[:hash_size] != want:
            raise SignatureError("special slot -%d does not match its blob" % slot)
    for slot in blobs:
        if 0 < slot < CSSLOT_ALTERNATE_CODEDIRECTORIES and slot > n_special:
            raise SignatureError("blob in slot %d is not covered by a special slot" % slot)
    identifier = cd[ident_offset:cd.index(b"\0", ident_offset)].decode("utf-8", "replace")
    return CodeDirectory(identifier, flags, name, page, code_limit, n_code)
