package org.leversc.fiji.volume.zarr;

import java.io.IOException;

/**
 * A Zarr v2 {@code dtype} this reader takes: 8-bit (unsigned or signed), 16-bit (unsigned or
 * signed) integers and 32-bit floats, either byte order.
 */
public final class ZarrDataType {

  private enum Kind {
    U1,
    I1,
    U2,
    I2,
    F4
  }

  private final String name;
  private final Kind kind;
  private final boolean bigEndian;

  private ZarrDataType(String name, Kind kind, boolean bigEndian) {
    this.name = name;
    this.kind = kind;
    this.bigEndian = bigEndian;
  }

  /**
   * Parses a {@code dtype} string ({@code "|u1"}, {@code "<u2"}, {@code ">f4"} …).
   *
   * @throws IOException naming the dtype where it is not one this reader takes
   */
  public static ZarrDataType parse(String dtype) throws IOException {
    if (dtype != null && dtype.length() == 3) {
      char order = dtype.charAt(0);
      String type = dtype.substring(1);
      boolean big = order == '>';
      if (order == '<' || order == '>' || order == '|') {
        switch (type) {
          case "u1":
            return new ZarrDataType(dtype, Kind.U1, false);
          case "i1":
            return new ZarrDataType(dtype, Kind.I1, false);
          case "u2":
            if (order != '|') {
              return new ZarrDataType(dtype, Kind.U2, big);
            }
            break;
          case "i2":
            if (order != '|') {
              return new ZarrDataType(dtype, Kind.I2, big);
            }
            break;
          case "f4":
            if (order != '|') {
              return new ZarrDataType(dtype, Kind.F4, big);
            }
            break;
          default:
            break;
        }
      }
    }
    throw new IOException(
        "dtype "
            + (dtype == null ? "null" : "\"" + dtype + "\"")
            + " is not supported (supported: |u1, |i1, <u2, >u2, <i2, >i2, <f4, >f4)");
  }

  /** The dtype string as the metadata gave it. */
  public String name() {
    return name;
  }

  /** Bytes per element. */
  public int size() {
    return switch (kind) {
      case U1, I1 -> 1;
      case U2, I2 -> 2;
      case F4 -> 4;
    };
  }

  /** Whether every value is an integer (all but float32). */
  public boolean integer() {
    return kind != Kind.F4;
  }

  /** Element {@code i} of decoded chunk bytes of an integer type, never through float. */
  long getLong(byte[] data, int i) {
    return switch (kind) {
      case U1 -> data[i] & 0xFF;
      case I1 -> data[i];
      case U2 -> u16(data, 2 * i);
      case I2 -> (short) u16(data, 2 * i);
      default -> throw new IllegalStateException(name + " is not an integer type");
    };
  }

  /** Element {@code i} of decoded chunk bytes as a float (exact for every integer type here). */
  float get(byte[] data, int i) {
    switch (kind) {
      case U1:
        return data[i] & 0xFF;
      case I1:
        return data[i];
      case U2:
        return u16(data, 2 * i);
      case I2:
        return (short) u16(data, 2 * i);
      default:
        {
          int at = 4 * i;
          int bits =
              bigEndian
                  ? (data[at] & 0xFF) << 24
                      | (data[at + 1] & 0xFF) << 16
                      | (data[at + 2] & 0xFF) << 8
                      | (data[at + 3] & 0xFF)
                  : (data[at] & 0xFF)
                      | (data[at + 1] & 0xFF) << 8
                      | (data[at + 2] & 0xFF) << 16
                      | (data[at + 3] & 0xFF) << 24;
          return Float.intBitsToFloat(bits);
        }
    }
  }

  private int u16(byte[] data, int at) {
    return bigEndian
        ? (data[at] & 0xFF) << 8 | (data[at + 1] & 0xFF)
        : (data[at] & 0xFF) | (data[at + 1] & 0xFF) << 8;
  }

  @Override
  public String toString() {
    return name;
  }
}
