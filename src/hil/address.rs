//! Where the PLC is: `AMS_NET_ID[@HOST[:PORT]]`, e.g. `5.80.201.232.1.1@192.168.1.20`.
//! Without a host, the NetId's first four numbers are its IPv4 address (TwinCAT's
//! default NetId is the IP address with `.1.1`); the TCP port defaults to ADS's 48898.

use std::net::{SocketAddr, ToSocketAddrs};

use crate::base::error::{Error, Result};

/// ADS's TCP port.
pub const ADS_TCP_PORT: u16 = 48898;

/// A PLC's address: its AMS NetId and where to reach it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PlcAddress {
    pub net_id: [u8; 6],
    pub host: String,
    pub tcp_port: u16,
    /// The AMS port of the PLC runtime (851 for TwinCAT 3's first one).
    pub ams_port: u16,
}

impl PlcAddress {
    /// Parses `--plc`; `argument` names the flag in errors.
    pub fn parse(text: &str, ams_port: u16, argument: &str) -> Result<PlcAddress> {
        let bad = |reason: &str| Error::argument(argument, text, reason.to_string());
        let (id, rest) = match text.split_once('@') {
            Some((id, rest)) => (id, Some(rest)),
            None => (text, None),
        };
        let parts: Vec<&str> = id.split('.').collect();
        if parts.len() != 6 {
            return Err(bad(
                "an AMS NetId has six numbers 0-255 separated by dots (e.g. 5.80.201.232.1.1)",
            ));
        }
        let mut net_id = [0u8; 6];
        for (k, p) in parts.iter().enumerate() {
            net_id[k] = p.parse().map_err(|_| {
                bad(&format!(
                    "`{p}` in the AMS NetId is not a number 0-255 (e.g. 5.80.201.232.1.1)"
                ))
            })?;
        }
        let (host, tcp_port) = match rest {
            None => (
                format!("{}.{}.{}.{}", net_id[0], net_id[1], net_id[2], net_id[3]),
                ADS_TCP_PORT,
            ),
            Some("") => return Err(bad("the host after `@` is empty")),
            Some(r) => match r.rsplit_once(':') {
                Some((h, p)) if !h.contains(':') => {
                    let port = p
                        .parse::<u16>()
                        .ok()
                        .filter(|&p| p > 0)
                        .ok_or_else(|| bad(&format!("`{p}` is not a TCP port 1-65535")))?;
                    if h.is_empty() {
                        return Err(bad("the host after `@` is empty"));
                    }
                    (h.to_string(), port)
                }
                _ => (r.to_string(), ADS_TCP_PORT),
            },
        };
        if ams_port == 0 {
            return Err(Error::argument(
                "--ads-port",
                ams_port,
                "must be an AMS port 1-65535 (851 for TwinCAT 3's first PLC runtime)",
            ));
        }
        Ok(PlcAddress {
            net_id,
            host,
            tcp_port,
            ams_port,
        })
    }

    /// The socket address, resolved once (a host that does not resolve is an error).
    pub fn socket(&self) -> Result<SocketAddr> {
        (self.host.as_str(), self.tcp_port)
            .to_socket_addrs()
            .ok()
            .and_then(|mut a| a.next())
            .ok_or_else(|| {
                Error::argument(
                    "--plc",
                    &self.host,
                    "the host does not resolve to an address",
                )
            })
    }

    pub fn net_id_text(&self) -> String {
        let n = self.net_id;
        format!("{}.{}.{}.{}.{}.{}", n[0], n[1], n[2], n[3], n[4], n[5])
    }

    /// `NetId:port at host:tcp`, for messages.
    pub fn label(&self) -> String {
        format!(
            "PLC {}:{} at {}:{}",
            self.net_id_text(),
            self.ams_port,
            self.host,
            self.tcp_port
        )
    }
}
