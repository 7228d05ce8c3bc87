package org.leversc.fiji.volume.zarr;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import com.sun.net.httpserver.HttpExchange;
import com.sun.net.httpserver.HttpServer;
import com.sun.net.httpserver.HttpsConfigurator;
import com.sun.net.httpserver.HttpsParameters;
import com.sun.net.httpserver.HttpsServer;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.BindException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.KeyStore;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import javax.net.ssl.KeyManagerFactory;
import javax.net.ssl.SNIMatcher;
import javax.net.ssl.SNIServerName;
import javax.net.ssl.SSLContext;
import javax.net.ssl.SSLParameters;
import javax.net.ssl.StandardConstants;
import javax.net.ssl.TrustManagerFactory;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Where {@link HttpStore} connects: a host is looked up once per connection, every address checked,
 * and the connection goes to exactly those addresses, so a name that answers differently to a
 * second lookup (DNS rebinding) cannot lead it to an unchecked one; https verifies the certificate
 * against the URL's host name and sends that name in SNI.
 */
class HttpStoreConnectionsTest {

  static final InetAddress ALLOWED = address("127.0.0.1");

  /** Loopback too on Linux; the tests' access refuses it, as a policy refuses a private one. */
  static final InetAddress REFUSED = address("127.0.0.2");

  @TempDir Path dir;
  final List<HttpServer> servers = new ArrayList<>();

  /** Requests each server answered, by its address. */
  final Map<InetAddress, AtomicInteger> served = new ConcurrentHashMap<>();

  @AfterEach
  void stop() {
    for (HttpServer s : servers) {
      s.stop(0);
    }
  }

  static InetAddress address(String literal) {
    try {
      return InetAddress.getByName(literal);
    } catch (UnknownHostException e) {
      throw new AssertionError(e);
    }
  }

  /** Answers every path with its own name, closing the connection after each answer. */
  private void handle(HttpExchange exchange, InetAddress at) throws IOException {
    try (exchange) {
      served.computeIfAbsent(at, a -> new AtomicInteger()).incrementAndGet();
      byte[] body = (at.getHostAddress() + exchange.getRequestURI().getPath()).getBytes();
      exchange.getResponseHeaders().add("Connection", "close");
      exchange.sendResponseHeaders(200, body.length);
      try (OutputStream out = exchange.getResponseBody()) {
        out.write(body);
      }
    }
  }

  /** Servers on both addresses at one port (a URL names one port), or null where none is free. */
  private Integer serveBoth() throws IOException {
    for (int attempt = 0; attempt < 20; attempt++) {
      HttpServer a = HttpServer.create(new InetSocketAddress(ALLOWED, 0), 0);
      int port = a.getAddress().getPort();
      HttpServer b;
      try {
        b = HttpServer.create(new InetSocketAddress(REFUSED, port), 0);
      } catch (BindException e) {
        a.stop(0);
        continue;
      }
      for (HttpServer s : List.of(a, b)) {
        InetAddress at = s.getAddress().getAddress();
        s.createContext("/", ex -> handle(ex, at));
        s.start();
        servers.add(s);
      }
      return port;
    }
    return null;
  }

  /** Allows every URL, and every address but {@link #REFUSED}. */
  static ZarrAccess access() {
    return ZarrAccess.of(
        ZarrLimits.DEFAULT.withTimeouts(Duration.ofSeconds(5), Duration.ofSeconds(10)),
        p -> true,
        u -> true,
        a -> a.equals(REFUSED) ? "an address this test refuses" : null);
  }

  /** Answers each lookup of a name with the next of {@code answers} (the last one repeated). */
  static final class Rebinding implements HostResolver {
    final List<String> asked = new CopyOnWriteArrayList<>();
    private final InetAddress[][] answers;

    Rebinding(InetAddress[]... answers) {
      this.answers = answers;
    }

    @Override
    public InetAddress[] resolve(String host) throws UnknownHostException {
      int n = asked.size();
      asked.add(host);
      if (!host.endsWith(".test")) {
        throw new UnknownHostException(host);
      }
      return answers[Math.min(n, answers.length - 1)].clone();
    }
  }

  private static String text(byte[] b) {
    return new String(b, StandardCharsets.UTF_8);
  }

  @Test
  void aNameThatRebindsAfterTheCheckCannotLeadAConnectionToTheNewAddress() throws IOException {
    Integer port = serveBoth();
    assumeTrue(port != null, "no port free on both loopback addresses");
    Rebinding dns = new Rebinding(new InetAddress[] {ALLOWED}, new InetAddress[] {REFUSED});
    try (HttpStore store =
        new HttpStore("http://data.test:" + port + "/img", access(), dns, null)) {
      assertEquals("127.0.0.1/img/a", text(store.get("a")), "the first connection");
      // The server closed that connection: the next one looks the name up again and gets the
      // refused address, which is checked before anything connects to it.
      IOException e = assertThrows(IOException.class, () -> store.get("b"));
      assertTrue(e.getMessage().contains("resolves to 127.0.0.2"), e.getMessage());
      assertTrue(e.getMessage().contains("data.test"), e.getMessage());
    }
    assertEquals(1, served.get(ALLOWED).get());
    assertEquals(null, served.get(REFUSED), "the refused address was connected to");
    assertEquals(List.of("data.test", "data.test"), dns.asked, "one lookup per connection");
  }

  @Test
  void aHostWithAnyRefusedAddressIsNotConnectedTo() throws IOException {
    Integer port = serveBoth();
    assumeTrue(port != null, "no port free on both loopback addresses");
    Rebinding dns = new Rebinding(new InetAddress[] {ALLOWED, REFUSED});
    try (HttpStore store = new HttpStore("http://both.test:" + port, access(), dns, null)) {
      IOException e = assertThrows(IOException.class, () -> store.get("x"));
      assertTrue(e.getMessage().contains("127.0.0.2"), e.getMessage());
    }
    assertTrue(served.isEmpty(), "nothing was connected to: " + served);
  }

  @Test
  void aRedirectToAHostThatResolvesToARefusedAddressIsNotFollowed() throws IOException {
    Integer port = serveBoth();
    assumeTrue(port != null, "no port free on both loopback addresses");
    // One more server, on the allowed address, that redirects to a name of the refused one.
    HttpServer redirecting = HttpServer.create(new InetSocketAddress(ALLOWED, 0), 0);
    redirecting.createContext(
        "/",
        ex -> {
          try (ex) {
            ex.getResponseHeaders()
                .add("Location", "http://inside.test:" + port + ex.getRequestURI().getPath());
            ex.sendResponseHeaders(302, -1);
          }
        });
    redirecting.start();
    servers.add(redirecting);
    HostResolver dns = host -> new InetAddress[] {host.startsWith("inside.") ? REFUSED : ALLOWED};
    String url = "http://outside.test:" + redirecting.getAddress().getPort();
    try (HttpStore store = new HttpStore(url, access(), dns, null)) {
      IOException e = assertThrows(IOException.class, () -> store.get("0/.zarray"));
      assertTrue(e.getMessage().contains("inside.test resolves to 127.0.0.2"), e.getMessage());
    }
    assertTrue(served.isEmpty(), "the refused address was connected to: " + served);
  }

  @Test
  void aLookupThatDoesNotAnswerFailsAtTheConnectTimeout() throws IOException {
    CountDownLatch answer = new CountDownLatch(1);
    HostResolver hanging =
        host -> {
          try {
            answer.await();
          } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
          }
          throw new UnknownHostException(host);
        };
    ZarrAccess quick =
        ZarrAccess.of(
            ZarrLimits.DEFAULT.withTimeouts(Duration.ofSeconds(1), Duration.ofSeconds(60)),
            p -> true,
            u -> true);
    try (HttpStore store = new HttpStore("http://slow.test:8000/img", quick, hanging, null)) {
      // More lookups than there are lookup threads: those waiting time out as well.
      for (int i = 0; i <= CheckedAddresses.LOOKUP_THREADS; i++) {
        String key = "k" + i;
        long t0 = System.nanoTime();
        IOException e = assertThrows(IOException.class, () -> store.get(key));
        long ms = (System.nanoTime() - t0) / 1_000_000;
        assertTrue(
            e.getMessage().contains("looking up slow.test took longer than 1000 ms"),
            e.getMessage());
        assertTrue(e.getMessage().contains("http://slow.test:8000/img/" + key), e.getMessage());
        assertTrue(ms < 20_000, "failed only after " + ms + " ms (the read timeout is 60 s)");
      }
    } finally {
      answer.countDown();
    }
  }

  /** A PKCS12 key store holding a self-signed certificate for {@code name}, made by keytool. */
  private Path keyStore(String name) throws Exception {
    Path keytool = Path.of(System.getProperty("java.home"), "bin", "keytool");
    assumeTrue(Files.isExecutable(keytool), "no keytool in this JDK");
    Path ks = dir.resolve("server.p12");
    Process p =
        new ProcessBuilder(
                keytool.toString(),
                "-genkeypair",
                "-alias",
                "server",
                "-keyalg",
                "EC",
                "-groupname",
                "secp256r1",
                "-dname",
                "CN=" + name,
                "-ext",
                "SAN=dns:" + name,
                "-validity",
                "2",
                "-storetype",
                "PKCS12",
                "-keystore",
                ks.toString(),
                "-storepass",
                "secret",
                "-keypass",
                "secret")
            .redirectErrorStream(true)
            .start();
    try (InputStream out = p.getInputStream()) {
      String log = new String(out.readAllBytes(), StandardCharsets.UTF_8);
      assertTrue(p.waitFor(60, TimeUnit.SECONDS) && p.exitValue() == 0, log);
    }
    return ks;
  }

  private static KeyStore load(Path ks) throws Exception {
    KeyStore k = KeyStore.getInstance("PKCS12");
    try (InputStream in = Files.newInputStream(ks)) {
      k.load(in, "secret".toCharArray());
    }
    return k;
  }

  @Test
  void httpsVerifiesTheHostNameAndSendsItInSniWhileConnectingToTheCheckedAddress()
      throws Exception {
    KeyStore keys = load(keyStore("data.test"));
    KeyManagerFactory kmf = KeyManagerFactory.getInstance(KeyManagerFactory.getDefaultAlgorithm());
    kmf.init(keys, "secret".toCharArray());
    SSLContext serverTls = SSLContext.getInstance("TLS");
    serverTls.init(kmf.getKeyManagers(), null, null);
    Set<String> sni = ConcurrentHashMap.newKeySet();
    HttpsServer https = HttpsServer.create(new InetSocketAddress(ALLOWED, 0), 0);
    https.setHttpsConfigurator(
        new HttpsConfigurator(serverTls) {
          @Override
          public void configure(HttpsParameters params) {
            SSLParameters p = serverTls.getDefaultSSLParameters();
            p.setSNIMatchers(
                List.of(
                    new SNIMatcher(StandardConstants.SNI_HOST_NAME) {
                      @Override
                      public boolean matches(SNIServerName name) {
                        sni.add(new String(name.getEncoded(), StandardCharsets.US_ASCII));
                        return true;
                      }
                    }));
            params.setSSLParameters(p);
          }
        });
    https.createContext("/", ex -> handle(ex, ALLOWED));
    https.start();
    servers.add(https);
    int port = https.getAddress().getPort();
    TrustManagerFactory tmf =
        TrustManagerFactory.getInstance(TrustManagerFactory.getDefaultAlgorithm());
    tmf.init(keys); // the self-signed certificate is the one trusted
    SSLContext clientTls = SSLContext.getInstance("TLS");
    clientTls.init(null, tmf.getTrustManagers(), null);
    Rebinding dns = new Rebinding(new InetAddress[] {ALLOWED});
    try (HttpStore store =
        new HttpStore("https://data.test:" + port + "/img", access(), dns, clientTls)) {
      assertArrayEquals("127.0.0.1/img/0/.zarray".getBytes(), store.get("0/.zarray"));
    }
    assertEquals(Set.of("data.test"), sni, "the name sent in SNI");
    // The same server and address under another name: its certificate does not name that host.
    try (HttpStore store =
        new HttpStore("https://other.test:" + port + "/img", access(), dns, clientTls)) {
      IOException e = assertThrows(IOException.class, () -> store.get("0/.zarray"));
      assertTrue(e.getMessage().contains("other.test"), e.getMessage());
    }
    assertEquals(1, served.get(ALLOWED).get(), "only the verified host was answered");
    // And a refused address is refused for https as for http.
    HostResolver rebound = host -> new InetAddress[] {REFUSED};
    try (HttpStore store =
        new HttpStore("https://data.test:" + port + "/img", access(), rebound, clientTls)) {
      IOException e = assertThrows(IOException.class, () -> store.get("0/.zarray"));
      assertTrue(e.getMessage().contains("resolves to 127.0.0.2"), e.getMessage());
    }
  }
}
