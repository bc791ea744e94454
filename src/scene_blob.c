/* scene_blob.c - the compiled-scene container: header, checksum, sections.
 *
 * All integers little-endian, no alignment needed (read byte by byte):
 *
 *   0   4  magic "SRBL"
 *   4   2  format version (SR_BLOB_VERSION)
 *   6   1  number of sections (1 or 2)
 *   7   1  0
 *   8   4  total length in bytes, header included
 *  12   4  CRC-32 (IEEE 802.3, as zlib's crc32) of bytes 0..11 and 16..end
 *  16      sections, each:
 *            0  1  math: 0 float (IEEE-754 binary32 scalars), 1 fixed (Q16.16)
 *            1  3  0
 *            4  4  payload length
 *            8     payload (scene_blob_write.c): the scene as the parser
 *                  produced it in that math, before sr_scene_prepare
 *
 * One blob may carry both maths (scanray --compile writes both unless
 * --math names one): each core then reads its own values and renders the
 * bytes its text parse renders. A blob with only the other math's section
 * is converted value by value (rounded to nearest) and renders close to,
 * not byte-identical with, the text (README: "Compiled scenes").
 */
#include "scene_blob.h"
#include "util.h"

static uint32_t sr_blob_crc(uint32_t crc, const unsigned char *p, size_t n)
{
    size_t i;
    int k;
    for (i = 0; i < n; i++) {
        crc ^= p[i];
        for (k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return crc;
}

static uint32_t sr_blob_checksum(const unsigned char *blob, size_t len)
{
    uint32_t crc = sr_blob_crc(0xFFFFFFFFu, blob, 12);
    return ~sr_blob_crc(crc, blob + SR_BLOB_HEADER_BYTES, len - SR_BLOB_HEADER_BYTES);
}

static uint32_t sr_le32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void sr_put_le32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)v;
    p[1] = (unsigned char)(v >> 8);
    p[2] = (unsigned char)(v >> 16);
    p[3] = (unsigned char)(v >> 24);
}

size_t sr_blob_join(const unsigned char *prev, size_t prev_len, const unsigned char *section,
                    size_t section_len, unsigned char *out)
{
    size_t len;
    if (prev_len >= SR_BLOB_HEADER_BYTES) {
        sr_memcopy(out, prev, prev_len);
        out[6] = (unsigned char)(out[6] + 1);
        len = prev_len;
    } else {
        out[0] = 'S';
        out[1] = 'R';
        out[2] = 'B';
        out[3] = 'L';
        out[4] = (unsigned char)SR_BLOB_VERSION;
        out[5] = (unsigned char)(SR_BLOB_VERSION >> 8);
        out[6] = 1;
        out[7] = 0;
        len = SR_BLOB_HEADER_BYTES;
    }
    sr_memcopy(out + len, section, section_len);
    len += section_len;
    sr_put_le32(out + 8, (uint32_t)len);
    sr_put_le32(out + 12, sr_blob_checksum(out, len));
    return len;
}

/* "offset N: a b" in err (a null a: the status's text, sr_sb_message) */
sr_status (sr_blob_error)(sr_error *err, sr_status st, size_t offset, const char *a, const char *b)
{
    if (err) {
        sr_strbuf sb;
        err->status = st;
        err->line = err->col = 0;
        sr_sb_init(&sb, err->msg, sizeof err->msg);
        sr_sb_puts(&sb, "compiled scene, offset ");
        sr_sb_putint(&sb, (long)offset);
        sr_sb_puts(&sb, ": ");
        sr_sb_message(&sb, st, a);
        if (b)
            sr_sb_puts(&sb, b);
    }
    return st;
}

sr_status sr_blob_check(const unsigned char *blob, size_t len, size_t *sec_off, size_t *sec_len,
                        int *math, sr_error *err)
{
    size_t off = SR_BLOB_HEADER_BYTES, total;
    unsigned n, i;
    int found = 0;
    if (len < 4 || blob[0] != 'S' || blob[1] != 'R' || blob[2] != 'B' || blob[3] != 'L')
        return sr_blob_error(err, SR_ERR_BLOB, 0, "bad magic (not a scene compiled by scanray --compile)", 0);
    if (len < SR_BLOB_HEADER_BYTES)
        return sr_blob_error(err, SR_ERR_BLOB, len, "truncated header", 0);
    /* an older version is refused, not read: keeping its reader would cost
     * every board image flash for blobs the host recompiles in a second */
    if ((blob[4] | blob[5] << 8) != SR_BLOB_VERSION)
        return sr_blob_error(err, SR_ERR_BLOB, 4,
                             (blob[4] | blob[5] << 8) < SR_BLOB_VERSION
                                 ? "older format version (recompile the scene: scanray --compile)"
                                 : "unknown format version (compile the scene again with this scanray)", 0);
    total = sr_le32(blob + 8);
    if (total != len)
        return sr_blob_error(err, SR_ERR_BLOB, total < len ? total : len,
                             total < len ? "bytes after the end" : "truncated (shorter than its header says)", 0);
    if (sr_le32(blob + 12) != sr_blob_checksum(blob, len))
        return sr_blob_error(err, SR_ERR_BLOB, 12, "checksum mismatch (the blob is damaged)", 0);
    n = blob[6];
    if (n < 1 || n > 2 || blob[7])
        return sr_blob_error(err, SR_ERR_BLOB, 6, "bad section count", 0);
    for (i = 0; i < n; i++) {
        size_t plen;
        int m;
        if (len - off < SR_BLOB_SECTION_HEADER_BYTES)
            return sr_blob_error(err, SR_ERR_BLOB, off, "truncated section header", 0);
        m = blob[off];
        if (m > SR_BLOB_MATH_FIXED || blob[off + 1] || blob[off + 2] || blob[off + 3] ||
            (i == 1 && m == *math))
            return sr_blob_error(err, SR_ERR_BLOB, off, "bad section math", 0);
        plen = sr_le32(blob + off + 4);
        if (plen > len - off - SR_BLOB_SECTION_HEADER_BYTES)
            return sr_blob_error(err, SR_ERR_BLOB, off + 4, "section longer than the blob", 0);
        if (!found) {   /* this build's math, else the first section */
            *math = m;
            *sec_off = off + SR_BLOB_SECTION_HEADER_BYTES;
            *sec_len = plen;
        }
        if (m == SR_FIXED) {
            *math = m;
            *sec_off = off + SR_BLOB_SECTION_HEADER_BYTES;
            *sec_len = plen;
            found = 1;
        }
        off += SR_BLOB_SECTION_HEADER_BYTES + plen;
    }
    if (off != len)
        return sr_blob_error(err, SR_ERR_BLOB, off, "bytes after the last section", 0);
    return SR_OK;
}
