/* Preloaded into the sanitized test runs only (./vtkfx test --sanitize):
 * dlclose does nothing, so libraries that Mesa and X load and unload (the DRI
 * driver) are still mapped when LeakSanitizer looks at the process's end, and
 * their allocations can be named (and suppressed in lsan.supp) instead of
 * showing as "<unknown module>". */
int dlclose(void* handle)
{
  (void)handle;
  return 0;
}
