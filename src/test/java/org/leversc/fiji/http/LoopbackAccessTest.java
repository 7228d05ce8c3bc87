package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class LoopbackAccessTest {

  @Test
  void hostsAreAuthoritiesOfALoopbackHostAndAtMostAPort() {
    for (String h :
        new String[] {"localhost", "LocalHost:3001", "127.0.0.1:1", "[::1]", " [::1]:80 "}) {
      assertTrue(LoopbackAccess.isLoopbackHost(h), h);
    }
    for (String h :
        new String[] {
          null,
          "",
          "localhost:80@evil.com",
          "evil.com#@localhost",
          "localhost/x",
          "localhost?x",
          "localhost:99999",
          "localhost.",
          "127.0.0.2",
          "[::1]evil.com",
          "[::2]"
        }) {
      assertFalse(LoopbackAccess.isLoopbackHost(h), h);
    }
  }

  @Test
  void originsAreParsedAsUrls() {
    for (String o :
        new String[] {"http://localhost", "HTTPS://127.0.0.1:8443", "http://[::1]:3001"}) {
      assertTrue(LoopbackAccess.isLoopbackOrigin(o), o);
    }
    for (String o :
        new String[] {
          "http://localhost:80@evil.com",
          "http://[::1]evil.com",
          "http://localhost/path",
          "http://localhost?q",
          "http://localhost#f",
          "ws://localhost",
          "localhost",
          "null",
          "file://",
          "http://localhost.evil.example"
        }) {
      assertFalse(LoopbackAccess.isLoopbackOrigin(o), o);
    }
  }

  @Test
  void fetchMetadataFromAnotherSiteIsRecognised() {
    assertTrue(LoopbackAccess.isFromAnotherSite("cross-site"));
    assertTrue(LoopbackAccess.isFromAnotherSite(" Same-Site"));
    assertFalse(LoopbackAccess.isFromAnotherSite("same-origin"));
    assertFalse(LoopbackAccess.isFromAnotherSite("none"));
    assertFalse(LoopbackAccess.isFromAnotherSite(null));
  }

  @Test
  void theBearerSchemeIsCaseInsensitiveAndTheTokenExact() {
    assertTrue(LoopbackAccess.carriesToken("Bearer t0k", "t0k"));
    assertTrue(LoopbackAccess.carriesToken("bEaReR   t0k ", "t0k"));
    assertFalse(LoopbackAccess.carriesToken("Bearer T0K", "t0k"));
    assertFalse(LoopbackAccess.carriesToken("Bearer t0k extra", "t0k"));
    assertFalse(LoopbackAccess.carriesToken("Basic t0k", "t0k"));
    assertFalse(LoopbackAccess.carriesToken("t0k", "t0k"));
    assertFalse(LoopbackAccess.carriesToken(null, "t0k"));
  }
}
