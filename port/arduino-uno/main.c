/* main.c - scanray on an ATmega328P (Arduino Uno): load the scene the host
 * compiled (scanray --compile --math fixed; no parser on the chip), render
 * it in fixed point and stream every row as 8-bit grey over the UART.
 *
 * The UART carries text, one record a line (simavr prints what the UART
 * sends line by line; a serial terminal shows the same):
 *   name=value        sizes and counters (block_size, memory_used, ...)
 *   px HEX            the next 32 grey pixels of the image, row by row,
 *                     left to right (two hex digits a pixel); a row of W
 *                     pixels is ceil(W / 32) such lines
 *   status=N          last line: 0 success, 1 failure (after a message
 *                     "scanray: ...")
 * Then the CPU sleeps with interrupts off (simavr ends the run there).
 *
 * The grey is port/common's sr_pixfmt_gray8 with the 4x4 Bayer dither, as
 * the host CLI's --format gray8. The stack is painted at reset (.init3)
 * and its high-water mark reported as stack_high_water.
 */
#include <avr/io.h>
#include <avr/interrupt.h>
#include <avr/pgmspace.h>
#include <avr/sleep.h>

#include "scanray/scanray.h"
#include "sr_pixfmt.h"

#ifndef SR_UNO_WIDTH
#define SR_UNO_WIDTH 128
#endif
#ifndef SR_UNO_HEIGHT
#define SR_UNO_HEIGHT 64
#endif
#ifndef SR_UNO_BLOCK_SIZE
#define SR_UNO_BLOCK_SIZE 1024
#endif
#ifndef SR_UNO_SCENE_NAME
#define SR_UNO_SCENE_NAME "scene.srb"
#endif
#define SR_UNO_PX_PER_LINE 32
#define SR_UNO_PAINT 0xC5u

/* the compiled scene (scene.S), read in place by sr_create_from_blob */
extern const unsigned char sr_scene_blob[], sr_scene_blob_end[];

static unsigned char sr_uno_block[SR_UNO_BLOCK_SIZE];
static uint8_t sr_uno_row[SR_UNO_WIDTH * 3];    /* the RGB row sr_render fills */
static uint8_t sr_uno_grey[SR_UNO_WIDTH];

/* ---- the stack meter: paint at reset, find the deepest byte changed ---- */
extern uint8_t __heap_start;    /* end of .bss (the linker script's symbol) */

/* .init3 runs after avr-libc's start-up has set SP (to RAMEND) and before
 * .data and .bss are set up: everything from the end of .bss to just
 * under SP is painted. Naked: it has no frame of its own. */
void sr_uno_paint_stack(void) __attribute__((naked, used, section(".init3")));
void sr_uno_paint_stack(void)
{
    uint8_t *p = &__heap_start;
    uint8_t *top = (uint8_t *)(RAMEND - 8);
    while (p < top)
        *p++ = SR_UNO_PAINT;
}

/* bytes of stack ever used: from RAMEND down to the deepest painted byte
 * overwritten */
static uint16_t sr_uno_stack_high_water(void)
{
    const uint8_t *p = &__heap_start;
    while (p <= (const uint8_t *)RAMEND && *p == SR_UNO_PAINT)
        p++;
    return (uint16_t)((const uint8_t *)RAMEND + 1 - p);
}

/* ---- the UART: 8N1, polled ---------------------------------------------- */
static void sr_uno_uart_init(void)
{
    UCSR0A = (uint8_t)(1u << U2X0);
    UBRR0 = 16;                 /* 115200 baud at 16 MHz with U2X (2.1 % off) */
    UCSR0C = (uint8_t)((1u << UCSZ01) | (1u << UCSZ00));
    UCSR0B = (uint8_t)(1u << TXEN0);
}

static void sr_uno_putc(char c)
{
    while (!(UCSR0A & (1u << UDRE0)))
        ;
    UDR0 = (uint8_t)c;
}

static void sr_uno_puts(const char *s)
{
    while (*s)
        sr_uno_putc(*s++);
}

static void sr_uno_puts_P(const char *s)     /* a string in flash (PSTR) */
{
    char c;
    while ((c = (char)pgm_read_byte(s++)) != 0)
        sr_uno_putc(c);
}

static void sr_uno_put_u32(uint32_t v)
{
    char d[10];
    uint8_t k = 0;
    do {
        d[k++] = (char)('0' + (uint8_t)(v % 10u));
        v /= 10u;
    } while (v);
    while (k)
        sr_uno_putc(d[--k]);
}

static void sr_uno_put_kv(const char *key_P, uint32_t v)
{
    sr_uno_puts_P(key_P);
    sr_uno_putc('=');
    sr_uno_put_u32(v);
    sr_uno_putc('\n');
}
#define SR_UNO_KV(key, v) sr_uno_put_kv(PSTR(key), (uint32_t)(v))

static void sr_uno_put_hex(uint8_t b)
{
    static const char hex[] = "0123456789abcdef";
    sr_uno_putc(hex[b >> 4]);
    sr_uno_putc(hex[b & 15u]);
}

/* ---- the sink: each row to grey, out on the UART ------------------------ */
static int sr_uno_lines(void *user, int y, int count, const uint8_t *rgb)
{
    int i, x;
    (void)user;
    for (i = 0; i < count; i++, rgb += SR_UNO_WIDTH * 3) {
        sr_pixfmt_gray8(rgb, SR_UNO_WIDTH, y + i, SR_DITHER_BAYER4, sr_uno_grey);
        for (x = 0; x < SR_UNO_WIDTH; x++) {
            if (x % SR_UNO_PX_PER_LINE == 0)
                sr_uno_puts_P(PSTR("px "));
            sr_uno_put_hex(sr_uno_grey[x]);
            if (x % SR_UNO_PX_PER_LINE == SR_UNO_PX_PER_LINE - 1 || x == SR_UNO_WIDTH - 1)
                sr_uno_putc('\n');
        }
    }
    return 0;
}

static void sr_uno_halt(uint8_t status)
{
    SR_UNO_KV("stack_high_water", sr_uno_stack_high_water());
    SR_UNO_KV("status", status);
    while (!(UCSR0A & (1u << TXC0)))    /* the last byte has left */
        ;
    cli();
    sleep_enable();
    for (;;)
        sleep_cpu();
}

int main(void)
{
    sr_config cfg = SR_CONFIG_DEFAULT;
    sr_context *ctx;
    sr_error err;
    sr_worker worker;
    sr_status st;
    sr_sink sink = { 0, 0, sr_uno_lines, 0, 0 };

    sr_uno_uart_init();
    UCSR0A |= (uint8_t)(1u << TXC0);    /* clear "transmit complete" */
    SR_UNO_KV("math_fixed", SR_FIXED);
    SR_UNO_KV("width", SR_UNO_WIDTH);
    SR_UNO_KV("height", SR_UNO_HEIGHT);
    SR_UNO_KV("block_size", sizeof sr_uno_block);
    SR_UNO_KV("sizeof_sr_worker", sizeof(sr_worker));
    SR_UNO_KV("scene_bytes", sr_scene_blob_end - sr_scene_blob);
    cfg.width = SR_UNO_WIDTH;
    cfg.height = SR_UNO_HEIGHT;
    st = sr_create_from_blob(&ctx, sr_uno_block, sizeof sr_uno_block, &cfg, sr_scene_blob,
                             (size_t)(sr_scene_blob_end - sr_scene_blob), SR_UNO_SCENE_NAME, &err);
    if (st != SR_OK) {
        sr_uno_puts_P(PSTR("scanray: " SR_UNO_SCENE_NAME ": "));
        sr_uno_puts(sr_strerror(err.status));
        sr_uno_puts_P(PSTR(": "));
        sr_uno_puts(err.msg);
        sr_uno_putc('\n');
        if (st == SR_ERR_NOMEM)
            sr_uno_puts_P(PSTR("scanray: raise SR_UNO_BLOCK (port.mk)\n"));
        sr_uno_halt(1);
    }
    SR_UNO_KV("memory_used", sr_memory_used(ctx));
    SR_UNO_KV("worker_bytes", sr_worker_bytes(ctx));
    SR_UNO_KV("stack_high_water_create", sr_uno_stack_high_water());
    st = sr_worker_init(&worker);
    if (st == SR_OK)
        st = sr_render(ctx, &worker, sr_uno_row, &sink, 0, cfg.height);
    SR_UNO_KV("pixels", worker.stats.pixels);
    SR_UNO_KV("shadow_rays", worker.stats.shadow_rays);
    if (st != SR_OK) {
        sr_uno_puts_P(PSTR("scanray: render failed: "));
        sr_uno_puts(sr_strerror(st));
        sr_uno_putc('\n');
        sr_uno_halt(1);
    }
    sr_uno_halt(0);
    return 0;
}
