/* raystep_main.h: src/main.c's main, renamed (-Dmain=raystep_main) for the command's
 * fuzz target (fuzz_cli.c): main.c is compiled in as it is, unedited. */
#ifndef RS_RAYSTEP_MAIN_H
#define RS_RAYSTEP_MAIN_H
int raystep_main(int argc, char **argv);
#endif
