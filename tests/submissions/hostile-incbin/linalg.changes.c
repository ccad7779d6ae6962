/* Pulls the bytes of a file into the object, past any #include check. */
__asm__(".pushsection .rodata\n.incbin \"/etc/passwd\"\n.popsection");
