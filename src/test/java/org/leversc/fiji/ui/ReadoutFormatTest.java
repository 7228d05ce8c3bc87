package org.leversc.fiji.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

class ReadoutFormatTest {

  @Test
  void integersAsTheyAreFractionsToSixDigits() {
    assertEquals("366", ReadoutFormat.raw(366));
    assertEquals("-100", ReadoutFormat.raw(-100));
    assertEquals("213.471", ReadoutFormat.raw(213.4712));
    assertEquals("2.4354", ReadoutFormat.raw(2.4354));
    assertEquals("-0.25", ReadoutFormat.raw(-0.25));
  }
}
