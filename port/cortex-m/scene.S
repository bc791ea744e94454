/* scene.S - the scene text, embedded at build time. SR_CM_SCENE is the
 * quoted path of the .pov file (port.mk passes it); the core reads it in
 * place, so it stays in flash and is not NUL-terminated. */
    .section .rodata.sr_scene, "a"
    .global sr_scene_text
    .global sr_scene_end
    .type   sr_scene_text, %object
sr_scene_text:
    .incbin SR_CM_SCENE
sr_scene_end:
    .size   sr_scene_text, sr_scene_end - sr_scene_text
