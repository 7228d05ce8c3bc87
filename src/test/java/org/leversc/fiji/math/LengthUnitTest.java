package org.leversc.fiji.math;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class LengthUnitTest {

  @Test
  void commonSpellingsReadAsOneUnit() {
    for (String u :
        new String[] {"um", "µm", "μm", "micron", "microns", "micrometer", "Micrometre"}) {
      assertEquals("µm", LengthUnit.canonical(u), u);
    }
    assertEquals("mm", LengthUnit.canonical("millimeter"));
    assertEquals("nm", LengthUnit.canonical(" nanometre "));
    assertEquals("voxels", LengthUnit.canonical("pixel"));
    assertEquals("µm", LengthUnit.canonical(null));
    assertEquals("µm", LengthUnit.canonical(" "));
    assertEquals("inch", LengthUnit.canonical("inch"));
  }

  @Test
  void labelsMoveToThePrefixTheLengthReadsBestIn() {
    assertEquals("1 mm", LengthUnit.label(1, "mm"));
    assertEquals("50 µm", LengthUnit.label(50, "um"));
    assertEquals("200 nm", LengthUnit.label(0.2, "micron"));
    assertEquals("5 mm", LengthUnit.label(5000, "µm"));
    assertEquals("20 mm", LengthUnit.label(20, "mm"));
    assertEquals("10 voxels", LengthUnit.label(10, "pixel"));
    assertEquals("1 voxel", LengthUnit.label(1, "voxels"));
    assertEquals("0.5 voxels", LengthUnit.label(0.5, "voxels"));
    assertEquals("2 inch", LengthUnit.label(2, "inch"));
  }
}
