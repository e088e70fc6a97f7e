<?xml version="1.0" encoding="UTF-8"?>
<fgcontrol-setup formatVersion="1" application="FGControl 0.1.0" setupUid="5b0f3a55-6f0e-4c1b-9b9e-000000000003" rootId="1000017" dataRevision="c222bbba-96f8-4ddd-ae49-922b3690f699">
 <object type="FactorGraph" name="grid 4x4" id="1000018">
  <section class="FactorGraph">
   <string name="inference">bp[schedule=seq,tol=1e-09,maxiter=10000,damping=0,threads=1,loopy=0]</string>
  </section>
  <object type="VariableNode" name="x00" id="1000019">
   <section class="Node">
    <point name="position" x="0" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x01" id="1000020">
   <section class="Node">
    <point name="position" x="200" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x02" id="1000021">
   <section class="Node">
    <point name="position" x="400" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x03" id="1000022">
   <section class="Node">
    <point name="position" x="600" y="0"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x10" id="1000023">
   <section class="Node">
    <point name="position" x="0" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x11" id="1000024">
   <section class="Node">
    <point name="position" x="200" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x12" id="1000025">
   <section class="Node">
    <point name="position" x="400" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x13" id="1000026">
   <section class="Node">
    <point name="position" x="600" y="200"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x20" id="1000027">
   <section class="Node">
    <point name="position" x="0" y="400"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x21" id="1000028">
   <section class="Node">
    <point name="position" x="200" y="400"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x22" id="1000029">
   <section class="Node">
    <point name="position" x="400" y="400"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x23" id="1000030">
   <section class="Node">
    <point name="position" x="600" y="400"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x30" id="1000031">
   <section class="Node">
    <point name="position" x="0" y="600"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x31" id="1000032">
   <section class="Node">
    <point name="position" x="200" y="600"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x32" id="1000033">
   <section class="Node">
    <point name="position" x="400" y="600"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="VariableNode" name="x33" id="1000034">
   <section class="Node">
    <point name="position" x="600" y="600"/>
   </section>
   <section class="VariableNode">
    <int name="states">2</int>
    <bool name="observed">false</bool>
    <doubles name="evidence"/>
    <reference name="evidenceSource" id="0"/>
   </section>
  </object>
  <object type="FactorNode" name="h00" id="1000035">
   <section class="Node">
    <point name="position" x="90" y="-70"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000019"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J00-right" id="1000036">
   <section class="Node">
    <point name="position" x="100" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000019"/>
    <reference name="variable1" id="1000020"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J00-down" id="1000037">
   <section class="Node">
    <point name="position" x="0" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000019"/>
    <reference name="variable1" id="1000023"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h01" id="1000038">
   <section class="Node">
    <point name="position" x="290" y="-70"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000020"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J01-right" id="1000039">
   <section class="Node">
    <point name="position" x="300" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000020"/>
    <reference name="variable1" id="1000021"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J01-down" id="1000040">
   <section class="Node">
    <point name="position" x="200" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000020"/>
    <reference name="variable1" id="1000024"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h02" id="1000041">
   <section class="Node">
    <point name="position" x="490" y="-70"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000021"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J02-right" id="1000042">
   <section class="Node">
    <point name="position" x="500" y="0"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000021"/>
    <reference name="variable1" id="1000022"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J02-down" id="1000043">
   <section class="Node">
    <point name="position" x="400" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000021"/>
    <reference name="variable1" id="1000025"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h03" id="1000044">
   <section class="Node">
    <point name="position" x="690" y="-70"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000022"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J03-down" id="1000045">
   <section class="Node">
    <point name="position" x="600" y="100"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000022"/>
    <reference name="variable1" id="1000026"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h10" id="1000046">
   <section class="Node">
    <point name="position" x="90" y="130"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000023"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J10-right" id="1000047">
   <section class="Node">
    <point name="position" x="100" y="200"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000023"/>
    <reference name="variable1" id="1000024"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J10-down" id="1000048">
   <section class="Node">
    <point name="position" x="0" y="300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000023"/>
    <reference name="variable1" id="1000027"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h11" id="1000049">
   <section class="Node">
    <point name="position" x="290" y="130"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000024"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J11-right" id="1000050">
   <section class="Node">
    <point name="position" x="300" y="200"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000024"/>
    <reference name="variable1" id="1000025"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J11-down" id="1000051">
   <section class="Node">
    <point name="position" x="200" y="300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000024"/>
    <reference name="variable1" id="1000028"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h12" id="1000052">
   <section class="Node">
    <point name="position" x="490" y="130"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000025"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J12-right" id="1000053">
   <section class="Node">
    <point name="position" x="500" y="200"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000025"/>
    <reference name="variable1" id="1000026"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J12-down" id="1000054">
   <section class="Node">
    <point name="position" x="400" y="300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000025"/>
    <reference name="variable1" id="1000029"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h13" id="1000055">
   <section class="Node">
    <point name="position" x="690" y="130"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000026"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J13-down" id="1000056">
   <section class="Node">
    <point name="position" x="600" y="300"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000026"/>
    <reference name="variable1" id="1000030"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h20" id="1000057">
   <section class="Node">
    <point name="position" x="90" y="330"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000027"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J20-right" id="1000058">
   <section class="Node">
    <point name="position" x="100" y="400"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000027"/>
    <reference name="variable1" id="1000028"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J20-down" id="1000059">
   <section class="Node">
    <point name="position" x="0" y="500"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000027"/>
    <reference name="variable1" id="1000031"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h21" id="1000060">
   <section class="Node">
    <point name="position" x="290" y="330"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000028"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J21-right" id="1000061">
   <section class="Node">
    <point name="position" x="300" y="400"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000028"/>
    <reference name="variable1" id="1000029"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J21-down" id="1000062">
   <section class="Node">
    <point name="position" x="200" y="500"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000028"/>
    <reference name="variable1" id="1000032"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h22" id="1000063">
   <section class="Node">
    <point name="position" x="490" y="330"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000029"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J22-right" id="1000064">
   <section class="Node">
    <point name="position" x="500" y="400"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000029"/>
    <reference name="variable1" id="1000030"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J22-down" id="1000065">
   <section class="Node">
    <point name="position" x="400" y="500"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000029"/>
    <reference name="variable1" id="1000033"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h23" id="1000066">
   <section class="Node">
    <point name="position" x="690" y="330"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000030"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J23-down" id="1000067">
   <section class="Node">
    <point name="position" x="600" y="500"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000030"/>
    <reference name="variable1" id="1000034"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h30" id="1000068">
   <section class="Node">
    <point name="position" x="90" y="530"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000031"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J30-right" id="1000069">
   <section class="Node">
    <point name="position" x="100" y="600"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000031"/>
    <reference name="variable1" id="1000032"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h31" id="1000070">
   <section class="Node">
    <point name="position" x="290" y="530"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000032"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J31-right" id="1000071">
   <section class="Node">
    <point name="position" x="300" y="600"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000032"/>
    <reference name="variable1" id="1000033"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h32" id="1000072">
   <section class="Node">
    <point name="position" x="490" y="530"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000033"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="J32-right" id="1000073">
   <section class="Node">
    <point name="position" x="500" y="600"/>
   </section>
   <section class="FactorNode">
    <int name="connections">2</int>
    <reference name="variable0" id="1000033"/>
    <reference name="variable1" id="1000034"/>
    <ints name="shape">2 2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
  <object type="FactorNode" name="h33" id="1000074">
   <section class="Node">
    <point name="position" x="690" y="530"/>
   </section>
   <section class="FactorNode">
    <int name="connections">1</int>
    <reference name="variable0" id="1000034"/>
    <ints name="shape">2</ints>
    <bool name="cpd">false</bool>
   </section>
  </object>
 </object>
 <gui/>
</fgcontrol-setup>
