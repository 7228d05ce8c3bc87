float fromPart = 1.0;
