/*
 * ncout.h - netCDF-4 output of the growphase command: field snapshots of
 * `simulate --fields FILE.nc` and the table of `sweep --out FILE.nc`.
 *
 * Files follow the CF conventions (CF-1.8): dimensions `time` and `X` (the
 * material coordinate, the tissue's initial position), variables
 * x, u, v, rho, lambda over (time, X), L and dLdt over time, and global
 * attributes for every parameter the run read, the scheme, its tolerance, the
 * error estimate and the growphase version.  Files are written whole or not
 * at all: to PATH.tmp.PID, fsync'ed, then renamed.  Field snapshots up to
 * 128 MB are kept in memory and written at the end (time of fixed length,
 * contiguous variables); beyond that they are streamed (time unlimited,
 * chunked).  Loading libnetcdf, creating the file and the HDF5 writes run on a
 * writer thread, beside the simulation (ncout.c).
 *
 * libnetcdf is loaded with dlopen on first use (libnetcdf.so.19, Debian's
 * libnetcdf19): linked at start-up it would pull in HDF5, curl and some forty
 * shared libraries and cost every growphase process several milliseconds
 * (measured: an empty program 12-26 ms here under load, 74-131 ms linked to
 * libnetcdf), whether or not it writes a netCDF file.
 */
#ifndef GP_CLI_NCOUT_H
#define GP_CLI_NCOUT_H

#include "growphase/gp_params.h"

/* 1 if PATH ends in ".nc" (netCDF output chosen by the file extension). */
int cli_nc_path(const char *path);

typedef struct cli_nc_fields cli_nc_fields;

/* What the file says about the run that made it. */
typedef struct cli_nc_meta {
  const gp_params *params; /* every used parameter becomes a global attribute */
  const char *scene;       /* or NULL */
  const char *scheme;      /* "paper" or "accurate" */
  const char *integrator;  /* or NULL */
  double tol;              /* NAN if none */
  double dt, dx;           /* NAN if none */
  int two_parts;
} cli_nc_meta;

/* Open PATH.tmp.PID for the field snapshots.  The material grid X is taken
 * from the first snapshot (the initial mesh); later meshes (after remeshing)
 * are interpolated onto it linearly, which is exact for the P1 fields on the
 * initial mesh's nodes and within the P1 interpolation error elsewhere. */
int cli_nc_fields_open(cli_nc_fields **w, const char *path, const cli_nc_meta *meta);
/* A new mesh level of the accurate scheme: the snapshots so far are dropped. */
int cli_nc_fields_restart(cli_nc_fields *w);
/* One snapshot: n nodes, ordered by X; rho may be NULL (imposed stress). */
int cli_nc_fields_append(cli_nc_fields *w, double t, int n, const double *x, const double *u, const double *v,
                         const double *rho);
/* Write the global attributes (`meta`, or NULL for the one given at open: the
 * method as resolved by the run) and the largest estimated error of L (NAN if
 * none), close, fsync and rename to PATH. */
int cli_nc_fields_commit(cli_nc_fields *w, const cli_nc_meta *meta, double L_err_max);
/* Close and delete the temporary file. */
void cli_nc_fields_abort(cli_nc_fields *w);

/* A table as netCDF: `nrows` rows of `ncols` columns, dimension `point`;
 * numeric columns as double variables (NaN as the CF _FillValue), text columns
 * as strings; grid columns named in `coords` are also stored as coordinates. */
typedef struct cli_nc_column {
  const char *name;
  int is_text;
  const double *num;       /* nrows values (is_text == 0) */
  const char *const *text; /* nrows strings (is_text == 1) */
} cli_nc_column;
int cli_nc_write_table(const char *path, const cli_nc_column *cols, int ncols, size_t nrows, const cli_nc_meta *meta,
                       const char *title);

#endif
