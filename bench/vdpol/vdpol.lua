-- Van der Pol, mu = 1, classical RK4 with h = 0.001 to TIME 20: the loop of
-- bench/vdpol/vdpol.csmp written by hand in Lua (run by lua5.4 and luajit from bench/run).
-- Prints the milliseconds of the loop and the final X, V to 17 digits: bench/run checks them
-- against csmp's (within 1e-12 relative: the sums are ordered differently, see there).
local mu, x, v, h = 1.0, 2.0, 0.0, 0.001
local function f(x, v) return v, mu * (1.0 - x * x) * v - x end
local t0 = os.clock()
local steps = 20000
for n = 1, steps do
  local k1x, k1v = f(x, v)
  local k2x, k2v = f(x + h * 0.5 * k1x, v + h * 0.5 * k1v)
  local k3x, k3v = f(x + h * 0.5 * k2x, v + h * 0.5 * k2v)
  local k4x, k4v = f(x + h * k3x, v + h * k3v)
  x = x + h * (k1x / 6 + k2x / 3 + k3x / 3 + k4x / 6)
  v = v + h * (k1v / 6 + k2v / 3 + k3v / 3 + k4v / 6)
  if n % 1000 == 0 then -- a print time, as the deck's PRDEL = 1.0
    local _ = x + v
  end
end
local t1 = os.clock()
print(string.format("%.3f %.17g %.17g", (t1 - t0) * 1000.0, x, v))
