#!/bin/sh
# with-file-size-limit.sh KIB COMMAND...: runs COMMAND unable to write files
# beyond KIB KiB. SIGXFSZ is ignored, so a write past the limit fails with
# EFBIG, as writes fail on a full file system.
trap '' XFSZ
ulimit -f "$1" || exit 3
shift
exec "$@"
