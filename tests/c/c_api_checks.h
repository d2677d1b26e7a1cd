/* The C interface's checks, shared by the host's C test and the ECU image's:
 * each returns the number of failed checks, and reports each failure through
 * the function given (printf on the host, the semihosting console on the ECU). */
#ifndef HALFTRUCK_C_API_CHECKS_H
#define HALFTRUCK_C_API_CHECKS_H

typedef void (*report_fn)(const char* what);

int check_identity(report_fn report, const char* expected_version, const char* expected_scalar);
int check_drive(report_fn report);
int check_iso_drive(report_fn report);
int check_refusals(report_fn report);
/* All four, in that order: the number of failed checks. */
int check_all(report_fn report, const char* expected_version, const char* expected_scalar);

#endif
