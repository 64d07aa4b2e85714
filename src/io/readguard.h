/* readguard: what a user sees when libhdf5 itself crashes on a damaged file.
 *
 * Debian's libhdf5 1.10.8 dereferences or frees bad pointers on some damaged files (see
 * tests/fuzz/h5-findings/). The read-only commands (export, results, render, xdmf) arm this guard
 * while they read: a fatal signal then prints "snapdisk: FILE: the HDF5 library crashed reading
 * this file (signal N): the file is damaged", removes the command's temporary output, and exits
 * with status 1 instead of dying by the signal. Nothing is armed unless sd_readguard_enable() was
 * called first (main.c does, for those commands only), so the fuzz target, which calls the readers
 * in-process, keeps the sanitizer's own reports. */
#ifndef SD_READGUARD_H
#define SD_READGUARD_H

/* Allow sd_readguard_begin to install the handlers (once, at the start of a read-only command). */
void sd_readguard_enable(void);
/* Reading `file` starts: handlers for SIGSEGV, SIGBUS, SIGABRT and SIGFPE (on an alternate stack). */
void sd_readguard_begin(const char *file);
/* The temporary output to remove if the library crashes (NULL: none). */
void sd_readguard_output(const char *tmp);
/* Reading is over: the default handlers again. */
void sd_readguard_end(void);

#endif
