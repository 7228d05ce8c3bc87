package org.leversc.fiji.http;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.Inet6Address;
import java.net.InetAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** What {@code POST /open} may open (SPEC §2a): roots after resolving links, http(s) URLs. */
class OpenPolicyTest {

  @TempDir Path tmp;

  private static int status(OpenPolicy p, String requested) {
    return assertThrows(HttpError.class, () -> p.check(requested), requested).status();
  }

  private static String message(OpenPolicy p, String requested) {
    return assertThrows(HttpError.class, () -> p.check(requested), requested).getMessage();
  }

  @Test
  void aFigureStartedWithoutRootsOrUrlsOpensNothing() throws Exception {
    Path img = Files.createDirectories(tmp.resolve("img.zarr"));
    assertEquals(403, status(OpenPolicy.NONE, img.toString()));
    assertTrue(message(OpenPolicy.NONE, img.toString()).contains("--open-roots"));
    assertEquals(403, status(OpenPolicy.NONE, "http://127.0.0.1:8000/img.zarr"));
    assertTrue(message(OpenPolicy.NONE, "https://example.org/a.zarr").contains("--open-urls"));
    assertEquals(403, status(new OpenPolicy(List.of(tmp), false), "http://localhost/a.zarr"));
  }

  @Test
  void pathsInsideARootOpenAsTheirRealPath() throws Exception {
    Path root = Files.createDirectories(tmp.resolve("data"));
    Path img = Files.createDirectories(root.resolve("sub/img.zarr"));
    OpenPolicy p = new OpenPolicy(List.of(root), false);
    assertEquals(img.toRealPath().toString(), p.check(img.toString()));
    assertEquals(root.toRealPath().toString(), p.check(root.toString()), "the root itself");
    assertEquals(img.toRealPath().toString(), p.check(root + "/sub/../sub/img.zarr"));
  }

  @Test
  void linksAreResolvedBeforeTheCheck() throws Exception {
    Path root = Files.createDirectories(tmp.resolve("data"));
    Path secret = Files.createDirectories(tmp.resolve("secret/img.zarr"));
    Path inside = Files.createDirectories(root.resolve("img.zarr"));
    Files.createSymbolicLink(root.resolve("escape"), secret);
    OpenPolicy p = new OpenPolicy(List.of(root), false);
    assertEquals(403, status(p, root.resolve("escape").toString()), "a link out of the root");
    assertTrue(message(p, root.resolve("escape").toString()).contains("outside"));
    assertEquals(403, status(p, root + "/../secret/img.zarr"), "dot-dot out of the root");
    // A link elsewhere that leads into a root is fine: what is read lies inside.
    Path outsideLink = Files.createSymbolicLink(tmp.resolve("shortcut"), inside);
    assertEquals(inside.toRealPath().toString(), p.check(outsideLink.toString()));
    // A root given through a link allows what lies under its target.
    Path rootLink = Files.createSymbolicLink(tmp.resolve("rootlink"), root);
    OpenPolicy viaLink = new OpenPolicy(List.of(rootLink), false);
    assertEquals(inside.toRealPath().toString(), viaLink.check(inside.toString()));
    assertEquals(inside.toRealPath().toString(), viaLink.check(rootLink + "/img.zarr"));
  }

  @Test
  void missingPathsAre404InsideARootAnd403Elsewhere() throws Exception {
    Path root = Files.createDirectories(tmp.resolve("data"));
    OpenPolicy p = new OpenPolicy(List.of(root), false);
    assertEquals(404, status(p, root.resolve("nothing.zarr").toString()));
    assertTrue(message(p, root.resolve("nothing.zarr").toString()).contains("no such"));
    assertEquals(403, status(p, tmp.resolve("elsewhere/nothing.zarr").toString()));
  }

  @Test
  void relativePathsAndOtherSchemesAreBadRequests() throws Exception {
    OpenPolicy p = new OpenPolicy(List.of(tmp), true);
    assertEquals(400, status(p, "img.zarr"));
    assertTrue(message(p, "img.zarr").contains("absolute"));
    assertEquals(400, status(p, ""));
    for (String u : new String[] {"ftp://example.org/a", "file:///etc", "s3://bucket/a.zarr"}) {
      assertEquals(400, status(p, u), u);
      assertTrue(message(p, u).contains("http"), u);
    }
    assertEquals(400, status(p, "http:///no-host"));
    // A public address, written as one: a host name would make the answer the resolver's (a
    // resolver that sinks unknown names to 0.0.0.0 would refuse it).
    assertEquals("https://93.184.215.14/a.zarr", p.check("https://93.184.215.14/a.zarr"));
    // Bare --open-urls: public hosts only; loopback must be listed.
    assertEquals(403, status(p, "HTTP://127.0.0.1:8123/a.zarr"));
    assertTrue(message(p, "http://127.0.0.1:8123/a.zarr").contains("--open-urls"));
    OpenPolicy listed = new OpenPolicy(List.of(tmp), true, List.of("127.0.0.1:8123"));
    assertEquals("HTTP://127.0.0.1:8123/a.zarr", listed.check("HTTP://127.0.0.1:8123/a.zarr"));
  }

  @Test
  void urlsAreAllowedByHostOrPrefixAndLinkLocalNever() throws Exception {
    OpenPolicy p =
        new OpenPolicy(
            List.of(), true, List.of("127.0.0.1:8123", "https://data.example/pub/", "10.1.2.3"));
    assertEquals("http://127.0.0.1:8123/a.zarr", p.check("http://127.0.0.1:8123/a.zarr"));
    assertEquals(403, status(p, "http://127.0.0.1:9999/a.zarr"), "another port");
    assertEquals(403, status(p, "https://data.example/public/a.zarr"), "not below the prefix");
    assertEquals(403, status(p, "https://data.example/pub/../private/a.zarr"));
    assertEquals(403, status(p, "https://data.example/pub/%2e%2e/private/a.zarr"));
    assertEquals(403, status(p, "http://data.example/pub/a.zarr"), "another scheme");
    assertTrue(p.access().allowsUrl(java.net.URI.create("https://data.example/pub/a/0/.zarray")));
    assertTrue(p.access().allowsUrl(java.net.URI.create("http://10.1.2.3/x")), "listed private");
    assertFalse(p.access().allowsUrl(java.net.URI.create("http://localhost:8123/a.zarr")));
    // Link-local is refused even where listed; public-only refuses private and loopback.
    OpenPolicy linkLocal = new OpenPolicy(List.of(), true, List.of("169.254.169.254"));
    assertEquals(403, status(linkLocal, "http://169.254.169.254/latest/meta-data"));
    OpenPolicy bare = new OpenPolicy(List.of(), true);
    for (String u :
        new String[] {
          "http://169.254.169.254/x", "http://[fe80::1]/x", "http://10.0.0.1/x",
          "http://192.168.1.1/x", "http://[::1]/x", "http://0.0.0.0/x"
        }) {
      assertEquals(403, status(bare, u), u);
    }
    assertThrows(IllegalArgumentException.class, () -> OpenPolicy.parseUrlPrefixes("ftp://x/"));
  }

  private static String refusal(OpenPolicy p, String address) throws Exception {
    return p.access().addressRefusal(InetAddress.getByName(address));
  }

  @Test
  void connectionsAreCheckedByTheAddressTheyGoTo() throws Exception {
    // What a connection is offered is checked address by address, whatever the name said before.
    OpenPolicy bare = new OpenPolicy(List.of(), true);
    OpenPolicy listed = new OpenPolicy(List.of(), true, List.of("data.example"));
    for (String a : new String[] {"10.0.0.1", "192.168.1.1", "127.0.0.1", "::1", "fd00::1"}) {
      assertTrue(refusal(bare, a).contains("--open-urls"), a);
      assertEquals(null, refusal(listed, a), "a listed host may be private: " + a);
    }
    for (String a : new String[] {"169.254.169.254", "fe80::1", "0.0.0.0", "224.0.0.1"}) {
      assertTrue(refusal(bare, a).contains("never fetched"), a);
      assertTrue(refusal(listed, a).contains("never fetched"), a);
    }
    assertEquals(null, refusal(bare, "93.184.215.14"), "a public address");
  }

  @Test
  void aBareListRefusesEveryAddressThatIsNotPublicWhereverItIsCarried() throws Exception {
    OpenPolicy bare = new OpenPolicy(List.of(), true);
    OpenPolicy listed = new OpenPolicy(List.of(), true, List.of("data.example"));
    for (String a :
        new String[] {
          "100.64.0.1",
          "100.100.100.200",
          "100.127.255.255", // shared (carrier-grade NAT)
          "192.0.0.170",
          "198.18.0.1",
          "198.19.255.255",
          "240.0.0.1",
          "255.255.255.255",
          "::10.0.0.1",
          "::127.0.0.1",
          "::100.100.100.200", // IPv4-compatible
          "64:ff9b::10.0.0.1",
          "64:ff9b::7f00:1",
          "64:ff9b::100.64.0.1", // NAT64
          "2002:a00:1::1",
          "2002:7f00:1::", // 6to4 of 10.0.0.1 and 127.0.0.1
          "64:ff9b:1::a00:1",
          "fc00::1"
        }) {
      assertTrue(refusal(bare, a).contains("--open-urls"), a + ": " + refusal(bare, a));
      assertEquals(null, refusal(listed, a), "a listed host may be private: " + a);
    }
    for (String a :
        new String[] {
          "0.1.2.3",
          "0.255.255.255",
          "::169.254.169.254",
          "64:ff9b::169.254.169.254",
          "2002:a9fe:a9fe::1",
          "::0.0.0.7",
          "64:ff9b::224.0.0.1"
        }) {
      assertTrue(refusal(bare, a).contains("never fetched"), a + ": " + refusal(bare, a));
      assertTrue(refusal(listed, a).contains("never fetched"), a + ": " + refusal(listed, a));
    }
    for (String a :
        new String[] {
          "100.63.255.255",
          "100.128.0.1",
          "192.0.1.1",
          "198.20.0.1",
          "223.255.255.1",
          "64:ff9b::93.184.215.14",
          "2002:5db8:d70e::1",
          "::ffff:93.184.215.14",
          "2606:4700::1111"
        }) {
      assertEquals(null, refusal(bare, a), "a public address: " + a);
    }
    // An IPv6 address object holding the IPv4-mapped form is judged by what it carries too.
    byte[] mapped = new byte[16];
    mapped[10] = (byte) 0xFF;
    mapped[11] = (byte) 0xFF;
    mapped[12] = (byte) 169;
    mapped[13] = (byte) 254;
    mapped[14] = (byte) 169;
    mapped[15] = (byte) 254;
    InetAddress v6 = Inet6Address.getByAddress(null, mapped, -1);
    String why = bare.access().addressRefusal(v6);
    assertTrue(why != null && why.contains("169.254.169.254"), v6 + ": " + why);
    assertTrue(refusal(bare, "::1").contains("--open-urls"), "::1 is loopback, carrying nothing");
  }

  @Test
  void rootsMustBeExistingDirectories() throws Exception {
    Path root = Files.createDirectories(tmp.resolve("a"));
    Path file = Files.writeString(tmp.resolve("f.txt"), "x");
    assertEquals(List.of(root), OpenPolicy.parseRoots(root.toString()));
    assertEquals(2, OpenPolicy.parseRoots(root + "," + tmp).size());
    for (String bad :
        new String[] {"", root + ",", tmp.resolve("missing").toString(), file.toString()}) {
      IllegalArgumentException e =
          assertThrows(IllegalArgumentException.class, () -> OpenPolicy.parseRoots(bad), bad);
      assertTrue(e.getMessage().startsWith("--open-roots"), e.getMessage());
    }
  }
}
