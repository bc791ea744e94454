/* scene.S - the compiled scene (scanray --compile), embedded at build time.
 * SR_UNO_BLOB is the quoted path of the .srb file (port.mk passes it). It
 * goes to .rodata, which avr-libc's linker script places in .data: the
 * core reads the blob through an ordinary (RAM) pointer, so on an AVR it is
 * copied from flash to RAM at reset and costs its size in both. */
    .section .rodata.sr_scene, "a"
    .global sr_scene_blob
    .global sr_scene_blob_end
sr_scene_blob:
    .incbin SR_UNO_BLOB
sr_scene_blob_end:
