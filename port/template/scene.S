/* scene.S - the scene text, embedded at build time. SR_TPL_SCENE is the
 * quoted path of the .pov file (port.mk passes it); the core reads it in
 * place (flash on a board), not NUL-terminated. */
    .section .rodata.sr_scene, "a"
    .global sr_scene_text
    .global sr_scene_end
sr_scene_text:
    .incbin SR_TPL_SCENE
sr_scene_end:
    .section .note.GNU-stack, "", %progbits
