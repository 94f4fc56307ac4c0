/* SPDX-License-Identifier: MIT
 * SPDX-FileCopyrightText: 2026 the fxrt authors */
/* demo.c (Arduino Mega 2560) - renders one built-in scene and writes the PPM,
 * a row at a time, over USART0, then `name: value` lines and the end marker.
 *
 * The Mega has no semihosting and no command line: the scene, the size and
 * the sampling are chosen when it is built (-DDEMO_SCENE=fxrt_builtin_card
 * -DDEMO_WIDTH=32 -DDEMO_HEIGHT=32 [-DDEMO_SAMPLING=FXRT_SAMPLING_CORNERS];
 * the scene's own size and sampling without them).  Only that scene is
 * linked: the other built-in scenes' tables would take RAM, as every const
 * table does on AVR that is not in program memory (avr-gcc copies .rodata
 * into RAM with .data).  DEMO_SCENE may also be the fxrt_builtin of tables
 * tools/nff2c wrote (mega2560.mk's MEGA_NFF=1): those are FXRT_FLASH tables,
 * in program memory with ports/mega2560/mega2560_config.h, for a library
 * built with FXRT_SCENE_IN_FLASH 1.
 *
 * What it writes on USART0, in order: the PPM file's bytes; the lines
 * `scene:`, `size:`, `instructions:`, `instructions_per_pixel:`,
 * `stack_bytes:` (or `fxrt-board: MESSAGE` when it fails); and the marker line
 * DEMO_END, which the runner (scripts/mega2560_run.sh) waits for and cuts off
 * with the lines.  The USART is polled (no interrupts); the program then
 * sleeps with interrupts off, and the runner stops QEMU.
 *
 * With -DDEMO_COUNTER=1 it counts the render's clock cycles on Timer1 (16
 * bits, the clock / 256: one tick each 256 cycles), for simavr or the board
 * itself: each reading is within one tick, and the count adds two readings a
 * row; overflows are caught from the TOV1 flag at each reading (one each
 * 16.7 million cycles: a row must take fewer).  Not under qemu-system-avr 7.2:
 * with -icount (needed for a count of instructions) a read of a timer register
 * stops it ("Bad icount read"), and without it the timers follow the host's
 * clock. */
#include <avr/io.h>
#include <stdint.h>
#include <string.h>

#include "fxrt.h"
#include "fxrt_builtin.h"
#include "fxrt_ppm.h"
#include "fxrt_render.h"

#ifndef DEMO_SCENE
#define DEMO_SCENE fxrt_builtin_card
#endif
extern const fxrt_builtin DEMO_SCENE; /* (declared again for nff2c's tables) */
#define DEMO_END "fxrt-board: end"
#ifndef DEMO_COUNTER
#define DEMO_COUNTER 0
#endif
#define DEMO_TICK_CYCLES 256u
/* Room for the scene's polygon, patch and cone fits (card, whitted and tiny
 * have none). */
#ifndef DEMO_FITS
#define DEMO_FITS 1
#endif
/* The workspace holds rows of this width: the image's when it is given. */
#ifndef DEMO_MAX_WIDTH
#if defined(DEMO_WIDTH)
#define DEMO_MAX_WIDTH DEMO_WIDTH
#else
#define DEMO_MAX_WIDTH 64
#endif
#endif

static uint8_t workspace[FXRT_RENDER_WORKSPACE(DEMO_MAX_WIDTH)];

/* ---- USART0, polled: 8 data bits, no parity, one stop bit ---- */

static void serial_start(void)
{
    UBRR0 = 8; /* 115200 baud at 16 MHz (QEMU sends at any rate) */
    UCSR0C = (uint8_t)(3u << UCSZ00);
    UCSR0B = (uint8_t)(1u << TXEN0);
}

static void serial_byte(uint8_t b)
{
    while (!(UCSR0A & (1u << UDRE0)))
        ;
    UDR0 = b;
}

static void serial_text(const char *s)
{
    while (*s)
        serial_byte((uint8_t)*s++);
}

static int serial_sink(void *context, const uint8_t *bytes, size_t count)
{
    (void)context;
    while (count--)
        serial_byte(*bytes++);
    return 0;
}

/* ---- the counter: Timer1, extended to 32 bits ---- */

#if DEMO_COUNTER

static uint16_t counter_high;

static void counter_start(void)
{
    TCCR1A = 0;
    TCCR1B = 0;
    TCNT1 = 0;
    TIFR1 = (uint8_t)(1u << TOV1);
    counter_high = 0;
    TCCR1B = (uint8_t)(1u << CS12); /* normal mode, clock / 256 */
}

static uint32_t counter_read(void)
{
    uint16_t low = TCNT1;
    if (TIFR1 & (1u << TOV1)) { /* wrapped before or after `low` was read: read it again */
        low = TCNT1;
        counter_high++;
        TIFR1 = (uint8_t)(1u << TOV1);
    }
    return (uint32_t)counter_high << 16 | low;
}
#else
static void counter_start(void) {}
static uint32_t counter_read(void) { return 0; }
#endif

typedef struct output {
    fxrt_ppm ppm;
    uint32_t mark;  /* counter reading when the render last resumed */
    uint32_t ticks; /* ticks spent rendering, not writing */
} output;

static int row_sink(void *context, uint32_t row, const uint8_t *rgb, uint32_t width)
{
    output *o = (output *)context;
    int failed;
    o->ticks += counter_read() - o->mark;
    failed = fxrt_ppm_row(&o->ppm, row, rgb, width);
    o->mark = counter_read();
    return failed;
}

/* ---- stack high-water mark: paint what lies below, see how much got used ---- */

extern char __heap_start[];
#define PAINT 0xA5u
#define STACK_TOP ((char *)RAMEND + 1)

__attribute__((noinline)) static void paint_stack(void)
{
    char *p = __heap_start, *limit = (char *)__builtin_frame_address(0) - 32;
    while (p < limit)
        *p++ = (char)PAINT;
}

static uint32_t stack_used(void)
{
    const char *p = __heap_start;
    while (p < STACK_TOP && (unsigned char)*p == PAINT)
        p++;
    return (uint32_t)(STACK_TOP - p);
}

/* ---- the lines after the file ---- */

static void serial_decimal(uint64_t v)
{
    char buf[21], *p = buf + sizeof buf - 1;
    *p = 0;
    do {
        *--p = (char)('0' + (char)(v % 10u));
        v /= 10u;
    } while (v);
    serial_text(p);
}

static void serial_line(const char *name, uint64_t v)
{
    serial_text(name);
    serial_text(": ");
    serial_decimal(v);
    serial_byte('\n');
}

__attribute__((noreturn)) static void finish(const char *message)
{
    if (message) {
        serial_text("fxrt-board: ");
        serial_text(message);
        serial_byte('\n');
    }
    serial_text(DEMO_END "\n");
    while (!(UCSR0A & (1u << TXC0))) /* the last byte sent */
        ;
    for (;;)
        __asm__ volatile("cli\n\tsleep");
}

/* Not inlined, so that its locals are not in main's frame during the render. */
__attribute__((noinline)) static void report(const fxrt_render_options *options, uint32_t ticks)
{
    uint32_t pixels = options->width * options->height;
    uint64_t cycles = (uint64_t)ticks * DEMO_TICK_CYCLES;
    serial_text("scene: ");
    serial_text(DEMO_SCENE.name);
    serial_byte('\n');
    serial_line("width", options->width);
    serial_line("height", options->height);
    if (DEMO_COUNTER) {
        serial_line("cycles", cycles);
        serial_line("cycles_per_pixel", (cycles + pixels / 2) / pixels);
    }
    serial_line("stack_bytes", stack_used());
}

int main(void)
{
    fxrt_scene scene;
    fxrt_plane_fit polygon_fits[DEMO_FITS], patch_fits[DEMO_FITS];
    fxrt_cone_fit cone_fits[DEMO_FITS];
    fxrt_scene_fits fits;
    fxrt_render_options options;
    fxrt_row_output rows;
    fxrt_status status;
    output out;

    serial_start();
    fits.polygon_fits = polygon_fits;
    fits.patch_fits = patch_fits;
    fits.cone_fits = cone_fits;
    if (fxrt_builtin_load(&DEMO_SCENE, &scene, &fits, &options) != FXRT_OK)
        finish("cannot load the scene (DEMO_FITS?)");
#if defined(DEMO_WIDTH) && defined(DEMO_HEIGHT)
    options.width = DEMO_WIDTH;
    options.height = DEMO_HEIGHT;
#endif
#if defined(DEMO_SAMPLING)
    options.sampling = DEMO_SAMPLING;
#endif
    if (options.width > DEMO_MAX_WIDTH)
        finish("the image is wider than DEMO_MAX_WIDTH");
    if (fxrt_ppm_begin(&out.ppm, serial_sink, NULL, options.width, options.height, 0) != FXRT_OK)
        finish("cannot write the header");
    rows.sink = row_sink;
    rows.context = &out;

    paint_stack();
    counter_start();
    out.ticks = 0;
    out.mark = counter_read();
    status = fxrt_render(&scene, &options, workspace, sizeof workspace, &rows, NULL);
    out.ticks += counter_read() - out.mark;
    if (status != FXRT_OK)
        finish(fxrt_status_text(status));
    report(&options, out.ticks);
    finish(NULL);
}
