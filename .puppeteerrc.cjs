/** Puppeteer uses the system Chromium; no browser is downloaded at install time. */
module.exports = {
  skipDownload: true,
  executablePath: process.env.PUPPETEER_EXECUTABLE_PATH || '/usr/bin/chromium',
};
