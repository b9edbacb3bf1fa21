// Placeholder translation unit so the library target exists; removed once dem/ has sources.
