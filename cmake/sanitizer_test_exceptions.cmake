# CTest include of the sanitizer tree (BIOAWARE_SANITIZE): the one test whose leak report comes
# from Debian's libraries rather than bioaware: OpenCV's VideoCapture probing camera backends
# leaks libusb device lists (libusb_get_device_list, and a module it unloads, which LSan cannot
# name so no suppression matches it). Leak checking only is off for it; ASan and UBSan stay on.
set_tests_properties(Capture.MissingSourceIsInputError PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
