/* embed_main.c - what the README's embedding example leaves to the user:
 * lcd_write_rows (here: an "LCD" that checks the rows arrive in order and
 * writes them to a file) and log_error (stderr), plus a main that reads a
 * scene and calls the example's render().
 *
 * usage: embed WIDTH HEIGHT SCENE.pov OUT.rgb
 * Exit 0 when render() returned 0 and exactly HEIGHT rows of WIDTH*3 bytes
 * arrived in order; prints "rows=N". */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "scanray/scanray.h"

int render(const char *scene, size_t len, void *lcd);

typedef struct test_lcd {
    FILE *f;
    int width, next_y;
} test_lcd;

int lcd_write_rows(void *user, int y, int count, const uint8_t *rgb)
{
    test_lcd *lcd = user;
    size_t n;
    if (!lcd || y != lcd->next_y || count < 1)
        return -1;
    n = (size_t)count * (size_t)lcd->width * 3u;
    if (fwrite(rgb, 1, n, lcd->f) != n)
        return -1;
    lcd->next_y += count;
    return 0;
}

void log_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
}

int main(int argc, char **argv)
{
    static char text[1 << 20];
    test_lcd lcd;
    size_t len;
    FILE *f;
    int rc, height;
    if (argc != 5)
        return 2;
    lcd.width = atoi(argv[1]);
    height = atoi(argv[2]);
    lcd.next_y = 0;
    if (!(f = fopen(argv[3], "rb")))
        return 2;
    len = fread(text, 1, sizeof text, f);
    fclose(f);
    if (!(lcd.f = fopen(argv[4], "wb")))
        return 2;
    rc = render(text, len, &lcd);
    if (fclose(lcd.f) != 0)
        rc = -1;
    printf("rows=%d\n", lcd.next_y);
    return rc == 0 && lcd.next_y == height ? 0 : 1;
}
