/* Mutants of a mesh file, for scripts/mutation-run: deterministic (the same
 * seed number gives the same mutants), of the kinds a careless tool or an
 * attacker makes: bytes flipped, the file cut short, a line repeated, a
 * number swapped for a huge, negative or non-finite one, a range deleted,
 * a range repeated.
 *
 *   mutate FILE COUNT OUTDIR SEED
 *
 * writes OUTDIR/m<seed>-<i>.<FILE's extension> for i < COUNT. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Largest input read. */
#define MAX_BYTES (16u << 20)

static uint64_t next(uint64_t *s)
{
    /* xorshift64* */
    *s ^= *s >> 12;
    *s ^= *s << 25;
    *s ^= *s >> 27;
    return *s * 2685821657736338717ull;
}

static size_t below(uint64_t *s, size_t n) { return n ? (size_t)(next(s) % n) : 0; }

/* The numbers a swap puts in place of one in the file. */
static const char *const numbers[] = {"-1",  "4294967295", "99999999999", "-2147483648", "0",
                                      "1e38", "-3e38",      "nan",         "inf",         "1e-45",
                                      "65536"};

/* Applies one mutation of kind k to buf[0, *n) (capacity cap). */
static void mutate(uint64_t *s, unsigned k, unsigned char *buf, size_t *n, size_t cap)
{
    size_t len = *n;
    if (len == 0)
        return;
    switch (k) {
    case 0: /* flip up to 8 bytes */
        for (size_t i = 0, m = 1 + below(s, 8); i < m; i++)
            buf[below(s, len)] = (unsigned char)next(s);
        break;
    case 1: /* cut short */
        *n = below(s, len);
        break;
    case 2: { /* repeat a line */
        size_t at = below(s, len), start = at, end = at;
        while (start > 0 && buf[start - 1] != '\n')
            start--;
        while (end < len && buf[end] != '\n')
            end++;
        if (end < len)
            end++;
        size_t line = end - start;
        if (line == 0 || len + line > cap)
            break;
        memmove(buf + end + line, buf + end, len - end);
        memcpy(buf + end, buf + start, line);
        *n = len + line;
        break;
    }
    case 3: { /* swap a number (a run of digits) for another */
        size_t at = below(s, len);
        while (at < len && !(buf[at] >= '0' && buf[at] <= '9'))
            at++;
        if (at == len)
            break;
        size_t end = at;
        while (end < len && buf[end] >= '0' && buf[end] <= '9')
            end++;
        const char *num = numbers[below(s, sizeof numbers / sizeof numbers[0])];
        size_t m = strlen(num);
        if (len - (end - at) + m > cap)
            break;
        memmove(buf + at + m, buf + end, len - end);
        memcpy(buf + at, num, m);
        *n = len - (end - at) + m;
        break;
    }
    case 4: { /* delete a range of up to 64 bytes */
        size_t at = below(s, len), m = 1 + below(s, 64);
        if (at + m > len)
            m = len - at;
        memmove(buf + at, buf + at + m, len - at - m);
        *n = len - m;
        break;
    }
    default: { /* repeat a range of up to 256 bytes */
        size_t at = below(s, len), m = 1 + below(s, 256);
        if (at + m > len)
            m = len - at;
        if (len + m > cap)
            break;
        memmove(buf + at + m, buf + at, len - at);
        *n = len + m;
        break;
    }
    }
}

int main(int argc, char **argv)
{
    if (argc != 5) {
        fprintf(stderr, "usage: mutate FILE COUNT OUTDIR SEED\n");
        return 2;
    }
    FILE *f = fopen(argv[1], "rb");
    if (!f) {
        perror(argv[1]);
        return 2;
    }
    unsigned char *src = malloc(MAX_BYTES);
    size_t len = src ? fread(src, 1, MAX_BYTES, f) : 0;
    fclose(f);
    const size_t cap = 2 * (size_t)MAX_BYTES;
    unsigned char *buf = malloc(cap);
    if (!src || !buf || len == 0) {
        fprintf(stderr, "mutate: cannot read %s\n", argv[1]);
        return 2;
    }
    const char *ext = strrchr(argv[1], '.');
    long count = strtol(argv[2], NULL, 10);
    uint64_t s = 0x9e3779b97f4a7c15ull ^ (uint64_t)strtoull(argv[4], NULL, 10);
    for (long i = 0; i < count; i++) {
        memcpy(buf, src, len);
        size_t n = len;
        for (size_t m = 0, times = 1 + below(&s, 3); m < times; m++)
            mutate(&s, (unsigned)below(&s, 6), buf, &n, cap);
        char name[4096];
        snprintf(name, sizeof name, "%s/m%s-%04ld%s", argv[3], argv[4], i, ext ? ext : "");
        FILE *o = fopen(name, "wb");
        if (!o || fwrite(buf, 1, n, o) != n || fclose(o) != 0) {
            perror(name);
            return 1;
        }
    }
    free(src);
    free(buf);
    return 0;
}
