camera { /* /* nested
