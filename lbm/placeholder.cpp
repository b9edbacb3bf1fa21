// Placeholder translation unit so the library target exists; removed once lbm/ has sources.
